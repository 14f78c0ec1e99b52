#include "FocusThreshold.h"

#include "vtkDeformationMeasures.h"
#include "vtkDeformationVolumeProperty.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace deformcast
{
namespace
{
/// The default threshold, and the largest |g| below which a field has none.
constexpr double DefaultThreshold = 0.1;
constexpr double NoGrowth = 1e-4;

/// Whether the voxel of @a mask nearest physical point @a x is nonzero.
bool InTissue(vtkImageData* mask, vtkDataArray* values, const double x[3])
{
  double index[3];
  mask->TransformPhysicalPointToContinuousIndex(x, index);
  const int* extent = mask->GetExtent();
  int ijk[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    ijk[axis] = static_cast<int>(std::lround(index[axis]));
    if (ijk[axis] < extent[2 * axis] || ijk[axis] > extent[2 * axis + 1])
    {
      return false;
    }
  }
  return values->GetComponent(mask->ComputePointId(ijk), 0) != 0.0;
}

std::string Number(double value)
{
  std::ostringstream text;
  text << std::setprecision(2) << value;
  return text.str();
}
}

double LargestGrowth(
  vtkImageData* field, vtkImageData* mask, vtkDeformationVolumeProperty* property)
{
  vtkNew<vtkDeformationMeasures> measures;
  measures->SetInputData(field);
  const bool gaussian = property->GetDerivativeMethod() == vtkDeformationMeasures::GAUSSIAN;
  measures->SetDerivativeMethod(
    gaussian ? vtkDeformationMeasures::GAUSSIAN : vtkDeformationMeasures::CENTRAL_DIFFERENCES);
  measures->SetScale(property->GetScale());
  measures->SetSigma(property->GetSigma());
  measures->ComputeMagnitudeOff();
  measures->ComputeDeterminantOff();
  measures->ComputeFoldMaskOff();
  measures->Update();
  vtkDataArray* growth =
    measures->GetOutput()->GetPointData()->GetArray(vtkDeformationMeasures::GrowthArrayName());
  vtkDataArray* tissue = mask ? mask->GetPointData()->GetScalars() : nullptr;
  double largest = 0.0;
  for (vtkIdType i = 0; growth && i < growth->GetNumberOfTuples(); ++i)
  {
    const double g = std::abs(growth->GetComponent(i, 0));
    if (std::isfinite(g) && g > largest)
    {
      double x[3];
      field->GetPoint(i, x);
      largest = !tissue || InTissue(mask, tissue, x) ? g : largest;
    }
  }
  return largest;
}

void ApplyFocusThreshold(const ParsedOptions& options, vtkImageData* field, vtkImageData* mask,
  vtkDeformationVolumeProperty* property)
{
  const bool given = options.Has("--threshold");
  double threshold = options.GetNumber("--threshold", DefaultThreshold);
  if (threshold < 0.0)
  {
    throw UsageError(
      "render: option --threshold needs T >= 0, not '" + options.Get("--threshold") + "'");
  }
  const bool growth = property->GetFocusMeasure() == vtkDeformationVolumeProperty::GROWTH;
  if (growth && field)
  {
    const double largest = LargestGrowth(field, mask, property);
    const std::string where = mask ? "over the mask" : "over the field";
    if (largest < NoGrowth)
    {
      std::cerr << "render: the field has no growth to show (largest |g| " << Number(largest) << " "
                << where << "): the focus is empty\n";
    }
    else if (given && threshold >= largest)
    {
      std::cerr << "render: warning: --threshold " << Number(threshold)
                << " hides the whole focus: the field's largest |g| is " << Number(largest) << " "
                << where << "; try --threshold " << Number(largest / 3.0) << "\n";
    }
    else if (!given && largest / 2.0 < DefaultThreshold)
    {
      threshold = largest / 2.0;
      std::cerr << "render: the field's largest |g| is " << Number(largest) << " " << where
                << ": the focus starts at |g| " << Number(threshold)
                << " (--threshold; 0.1 would hide it)\n";
      if (!options.Has("--focus-interest"))
      {
        const double interest[2] = { threshold, 3.0 * threshold };
        property->SetFocusInterest(interest);
      }
    }
  }
  if (!given && !options.Has("--opacity") && !options.Has("--threshold-full") &&
    threshold == DefaultThreshold)
  {
    return;
  }
  // The opacity ramps up over the threshold's width above it, which also
  // gives limb darkening its rim.
  const double opacity = options.GetNumber("--opacity", 0.5);
  const double full = options.GetNumber("--threshold-full", threshold * 3.0 + 1e-6);
  if (!(full > threshold))
  {
    throw UsageError("render: option --threshold-full needs F above the threshold, not '" +
      options.Get("--threshold-full") + "'");
  }
  if (growth)
  {
    property->SetGrowthOpacity(
      vtkDeformationVolumeProperty::OpacityRamp(threshold, full, opacity, 1.0));
  }
  else if (given)
  {
    property->SetMagnitudeOpacity(
      vtkDeformationVolumeProperty::OpacityRamp(threshold, full, opacity, full));
  }
}
}
