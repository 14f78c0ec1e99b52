#include "TissueMask.h"

#include "vtkDeformationVolumeMapper.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageThreshold.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <cmath>

namespace deformcast
{
namespace
{
/// Whether @a inner's box lies inside @a outer's, to a tenth of a voxel.
bool BoxInside(vtkImageData* inner, vtkImageData* outer)
{
  double in[6], out[6], spacing[3];
  inner->GetBounds(in);
  outer->GetBounds(out);
  outer->GetSpacing(spacing);
  for (int axis = 0; axis < 3; ++axis)
  {
    const double slack = 0.1 * std::abs(spacing[axis]);
    if (in[2 * axis] < out[2 * axis] - slack || in[2 * axis + 1] > out[2 * axis + 1] + slack)
    {
      return false;
    }
  }
  return true;
}

/// 255 where @a values >= @a lowest, 0 elsewhere: what VTK's binary mask reads.
vtkSmartPointer<vtkImageData> Binary(vtkImageData* values, double lowest)
{
  vtkNew<vtkImageThreshold> threshold;
  threshold->SetInputData(values);
  threshold->ThresholdByUpper(lowest);
  threshold->SetInValue(255);
  threshold->SetOutValue(0);
  threshold->SetOutputScalarTypeToUnsignedChar();
  threshold->Update();
  return threshold->GetOutput();
}
}

std::vector<OptionSpec> MaskSpecs()
{
  return {
    { "--mask", "FILE",
      "draw only where this image (on the scalar's grid) is nonzero: limits the focus to "
      "tissue (default none)" },
    { "--mask-threshold", "V",
      "draw only where the scalar is >= V: limits the focus to tissue (default none)" },
  };
}

void ApplyMask(const ParsedOptions& options, vtkImageData* scalar, vtkImageData* field,
  vtkDeformationVolumeMapper* mapper)
{
  const bool file = options.Has("--mask");
  if (!file && !options.Has("--mask-threshold"))
  {
    return;
  }
  if (file && options.Has("--mask-threshold"))
  {
    throw UsageError("render: give --mask FILE or --mask-threshold V, not both");
  }
  const std::string option = file ? "--mask" : "--mask-threshold";
  if (!scalar)
  {
    throw UsageError("render: option " + option +
      " needs a scalar (--scalar FILE): the mask "
      "lies on its grid");
  }
  if (field && !BoxInside(field, scalar))
  {
    throw UsageError("render: option " + option +
      " needs the field's box inside the scalar's: the mask lies on the scalar's grid");
  }
  vtkSmartPointer<vtkImageData> mask;
  if (file)
  {
    const std::string path = options.Get("--mask");
    vtkSmartPointer<vtkImageData> image = ReadInput(options, path, "render");
    vtkDataArray* values = image->GetPointData()->GetScalars();
    int dimensions[3], expected[3];
    image->GetDimensions(dimensions);
    scalar->GetDimensions(expected);
    if (!values || values->GetNumberOfComponents() != 1)
    {
      throw UsageError("render: '" + path + "': no 1-component point scalars (the mask)");
    }
    if (dimensions[0] != expected[0] || dimensions[1] != expected[1] ||
      dimensions[2] != expected[2])
    {
      throw UsageError("render: '" + path + "': the mask's grid (" + std::to_string(dimensions[0]) +
        " x " + std::to_string(dimensions[1]) + " x " + std::to_string(dimensions[2]) +
        ") is not the scalar's (" + std::to_string(expected[0]) + " x " +
        std::to_string(expected[1]) + " x " + std::to_string(expected[2]) + ")");
    }
    // Nonzero is tissue: negative values too.
    vtkNew<vtkImageThreshold> nonzero;
    nonzero->SetInputData(image);
    nonzero->ThresholdBetween(0.0, 0.0);
    nonzero->SetInValue(0);
    nonzero->SetOutValue(255);
    nonzero->SetOutputScalarTypeToUnsignedChar();
    nonzero->Update();
    mask = nonzero->GetOutput();
  }
  else
  {
    mask = Binary(scalar, options.GetNumber("--mask-threshold", 0.0));
  }
  mask->SetOrigin(scalar->GetOrigin());
  mask->SetSpacing(scalar->GetSpacing());
  mask->SetDirectionMatrix(scalar->GetDirectionMatrix());
  mapper->SetMaskInput(mask);
  mapper->SetMaskTypeToBinary();
}
}
