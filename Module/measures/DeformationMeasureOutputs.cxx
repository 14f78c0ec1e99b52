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

bool MeasureOutputs::Allocate(int precision, const MeasureSelection& selection, vtkIdType points)
{
  const int real = precision == vtkAlgorithm::DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT;
  bool allocated = true;
  const auto output = [&](vtkSmartPointer<vtkDataArray>& array, bool on, int dataType,
                        const char* name, int components)
  {
    array = on ? OutputArray(array, dataType, name, components, points) : nullptr;
    allocated = allocated && (array || !on);
  };
  output(
    this->Magnitude, selection.Magnitude, real, vtkDeformationMeasures::MagnitudeArrayName(), 1);
  output(this->Determinant, selection.Determinant, real,
    vtkDeformationMeasures::DeterminantArrayName(), 1);
  output(this->Growth, selection.Growth, real, vtkDeformationMeasures::GrowthArrayName(), 1);
  output(this->LogDeterminant, selection.LogDeterminant, real,
    vtkDeformationMeasures::LogDeterminantArrayName(), 1);
  output(this->FoldMask, selection.FoldMask, VTK_UNSIGNED_CHAR,
    vtkDeformationMeasures::FoldMaskArrayName(), 1);
  output(this->Jacobian, selection.Jacobian, real, vtkDeformationMeasures::JacobianArrayName(), 9);
  output(this->NonDiffeomorphicVolume, selection.NonDiffeomorphicVolume, real,
    vtkDeformationMeasures::NonDiffeomorphicVolumeArrayName(), 1);
  return allocated;
}

void MeasureOutputs::AddTo(vtkPointData* pointData) const
{
  for (vtkDataArray* array : { this->Magnitude, this->Determinant, this->Growth,
         this->LogDeterminant, this->FoldMask, this->Jacobian, this->NonDiffeomorphicVolume })
  {
    if (array)
    {
      pointData->AddArray(array);
    }
  }
}
}
