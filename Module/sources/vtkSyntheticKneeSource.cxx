#include "vtkSyntheticKneeSource.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSyntheticKneeSource);

namespace
{
const double Size[3] = { 153.6, 153.6, 160.0 };
const double JointHeight = 80.0;
const double HalfGap = 3.0;

/// 1 well inside a boundary at signed distance 0 (negative inside), 0 well outside.
double Inside(double signedDistance)
{
  return 1.0 / (1.0 + std::exp(signedDistance / 0.6));
}

/// A bone: a cylinder of @a radius along z whose end towards the joint is a
/// hemisphere; @a end is the height of its tip, @a up whether it extends upwards.
double BoneDistance(double r, double z, double radius, double end, bool up)
{
  const double capCentre = up ? end + radius : end - radius;
  const bool beyondCap = up ? z > capCentre : z < capCentre;
  if (beyondCap)
  {
    return r - radius;
  }
  return std::sqrt(r * r + (z - capCentre) * (z - capCentre)) - radius;
}
}

vtkSyntheticKneeSource::vtkSyntheticKneeSource()
{
  this->SetNumberOfInputPorts(0);
}

void vtkSyntheticKneeSource::GetSize(double size[3])
{
  std::copy(Size, Size + 3, size);
}

void vtkSyntheticKneeSource::GetSpacing(double spacing[3]) const
{
  for (int axis = 0; axis < 3; ++axis)
  {
    spacing[axis] = Size[axis] / std::max(1, this->Dimensions[axis]);
  }
}

double vtkSyntheticKneeSource::Evaluate(const double x[3])
{
  const double dx = x[0] - 0.5 * Size[0], dy = x[1] - 0.5 * Size[1], z = x[2];
  const double r = std::sqrt(dx * dx + dy * dy);
  // Layers from outside in; each one replaces what lies around it.
  double value = 0.0;
  value += (0.55 - value) * Inside(r - 70.0); // skin
  value += (0.25 - value) * Inside(r - 69.0); // fat
  value += (0.45 - value) * Inside(r - 60.0); // muscle
  for (bool femur : { true, false })
  {
    const double end = femur ? JointHeight + HalfGap : JointHeight - HalfGap;
    const double radius = femur ? 24.0 : 22.0;
    const double cartilage = BoneDistance(r, z, radius + 2.0, end, femur);
    const double cortex = BoneDistance(r, z, radius, end + (femur ? 2.0 : -2.0), femur);
    const double marrow = BoneDistance(r, z, radius - 3.0, end + (femur ? 2.0 : -2.0), femur);
    value += (0.65 - value) * Inside(cartilage);
    value += (1.0 - value) * Inside(cortex);
    value += (0.75 - value) * Inside(marrow);
  }
  return value;
}

int vtkSyntheticKneeSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(2, this->Dimensions[0]) - 1, 0,
    std::max(2, this->Dimensions[1]) - 1, 0, std::max(2, this->Dimensions[2]) - 1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  double spacing[3];
  this->GetSpacing(spacing);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  const double origin[3] = { 0.5 * spacing[0], 0.5 * spacing[1], 0.5 * spacing[2] };
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkSyntheticKneeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkInformation* info = outputVector->GetInformationObject(0);
  output->SetExtent(info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
  output->SetSpacing(info->Get(vtkDataObject::SPACING()));
  output->SetOrigin(info->Get(vtkDataObject::ORIGIN()));
  vtkNew<vtkFloatArray> values;
  values->SetName(ScalarArrayName());
  values->SetNumberOfTuples(output->GetNumberOfPoints());
  float* data = values->GetPointer(0);
  int dimensions[3];
  output->GetDimensions(dimensions);
  const double* spacing = output->GetSpacing();
  const double* origin = output->GetOrigin();
  vtkSMPTools::For(0, output->GetNumberOfPoints(),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const vtkIdType index[3] = { id % dimensions[0], (id / dimensions[0]) % dimensions[1],
          id / (static_cast<vtkIdType>(dimensions[0]) * dimensions[1]) };
        const double x[3] = { origin[0] + spacing[0] * index[0], origin[1] + spacing[1] * index[1],
          origin[2] + spacing[2] * index[2] };
        data[id] = static_cast<float>(Evaluate(x));
      }
    });
  output->GetPointData()->SetScalars(values);
  return 1;
}

void vtkSyntheticKneeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << "\n";
}
