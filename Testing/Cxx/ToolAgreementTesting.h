// Helpers of the tests that hold DeformCast's transforms to the registration
// tools' own output: their images read as DeformCast reads them, and the
// largest difference of two arrays.
#ifndef ToolAgreementTesting_h
#define ToolAgreementTesting_h

#include "DeformCastTesting.h"
#include "vtkDeformationIO.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace tool_agreement
{
/// The image at @a path, or null with the reader's reason counted as a failure.
inline vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = vtkDeformationIO::Read(path, error);
  if (!image)
  {
    std::cerr << error << "\n";
    ++deformcast_testing::FailureCount();
  }
  return image;
}

/// The difference of @a a from @a expected (relative to |expected| with @a relative).
inline double Difference(double a, double expected, bool relative)
{
  const double difference = std::abs(a - expected);
  return relative ? difference / std::abs(expected) : difference;
}

/// The largest difference of two arrays' components.
inline double LargestDifference(vtkDataArray* a, vtkDataArray* b, bool relative = false)
{
  double largest = 0.0;
  for (vtkIdType value = 0; value < a->GetNumberOfValues(); ++value)
  {
    largest = std::max(largest,
      Difference(
        a->GetVariantValue(value).ToDouble(), b->GetVariantValue(value).ToDouble(), relative));
  }
  return largest;
}

/// The largest difference over the voxels of @a grid at least @a margin from every face.
inline double LargestDifferenceInside(
  vtkImageData* grid, vtkDataArray* a, vtkDataArray* b, int margin, bool relative)
{
  int size[3];
  grid->GetDimensions(size);
  double largest = 0.0;
  for (int k = margin; k < size[2] - margin; ++k)
  {
    for (int j = margin; j < size[1] - margin; ++j)
    {
      for (int i = margin; i < size[0] - margin; ++i)
      {
        const vtkIdType id = i + size[0] * (j + static_cast<vtkIdType>(size[1]) * k);
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        {
          largest =
            std::max(largest, Difference(a->GetComponent(id, c), b->GetComponent(id, c), relative));
        }
      }
    }
  }
  return largest;
}
}

#endif
