#include "DeformationMeasureOutputs.h"

#include "DeformationLargeAllocation.h"
#include "vtkDeformationMeasures.h"

#include "vtkPointData.h"

namespace deformcast
{
namespace
{
/// @a last if it has the layout and nobody else holds it, else a new array
/// (null when the memory cannot be had).
vtkSmartPointer<vtkDataArray> OutputArray(const vtkSmartPointer<vtkDataArray>& last, int dataType,
  const char* name, int components, vtkIdType tuples)
{
  if (last && last->GetReferenceCount() == 1 && last->GetDataType() == dataType &&
    last->GetNumberOfComponents() == components && last->GetNumberOfTuples() == tuples)
  {
    last->Modified();
    return last;
  }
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
  this->Magnitude =
    OutputArray(this->Magnitude, real, vtkDeformationMeasures::MagnitudeArrayName(), 1, points);
  this->Determinant =
    OutputArray(this->Determinant, real, vtkDeformationMeasures::DeterminantArrayName(), 1, points);
  this->Growth =
    OutputArray(this->Growth, real, vtkDeformationMeasures::GrowthArrayName(), 1, points);
  this->FoldMask = OutputArray(
    this->FoldMask, VTK_UNSIGNED_CHAR, vtkDeformationMeasures::FoldMaskArrayName(), 1, points);
  this->Jacobian = jacobian
    ? OutputArray(this->Jacobian, real, vtkDeformationMeasures::JacobianArrayName(), 9, points)
    : nullptr;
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
