#include "DeformationMeasureOutputs.h"

#include "DeformationLargeAllocation.h"
#include "vtkDeformationMeasures.h"

#include "vtkPointData.h"

namespace deformview
{
namespace
{
/// Null when the memory cannot be had.
vtkSmartPointer<vtkDataArray> NewOutputArray(
  int dataType, const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(dataType));
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = components * tuples;
  void* memory = AllocateLarge(static_cast<size_t>(values) * array->GetDataTypeSize());
  if (!memory)
  {
    return nullptr;
  }
  array->SetVoidArray(memory, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return array;
}
}

bool MeasureOutputs::Allocate(int precision, bool jacobian, vtkIdType points)
{
  const int real = precision == vtkAlgorithm::DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT;
  this->Magnitude = NewOutputArray(real, vtkDeformationMeasures::MagnitudeArrayName(), 1, points);
  this->Determinant =
    NewOutputArray(real, vtkDeformationMeasures::DeterminantArrayName(), 1, points);
  this->Growth = NewOutputArray(real, vtkDeformationMeasures::GrowthArrayName(), 1, points);
  this->FoldMask =
    NewOutputArray(VTK_UNSIGNED_CHAR, vtkDeformationMeasures::FoldMaskArrayName(), 1, points);
  if (jacobian)
  {
    this->Jacobian = NewOutputArray(real, vtkDeformationMeasures::JacobianArrayName(), 9, points);
  }
  return this->Magnitude && this->Determinant && this->Growth && this->FoldMask &&
    (this->Jacobian || !jacobian);
}

void MeasureOutputs::AddTo(vtkPointData* pointData) const
{
  for (vtkDataArray* array :
    { this->Magnitude, this->Determinant, this->Growth, this->FoldMask, this->Jacobian })
  {
    if (array)
    {
      pointData->AddArray(array);
    }
  }
}
}
