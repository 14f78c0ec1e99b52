/**
 * @file DeformationMeasureOutputs.h
 * @brief The point arrays that one vtkDeformationMeasures execution writes
 * (private to the module).
 */
#ifndef DeformationMeasureOutputs_h
#define DeformationMeasureOutputs_h

#include "DeformationMeasureWriter.h"

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"

class vtkPointData;

namespace deformcast
{
/// One execution's output arrays.
struct MeasureOutputs
{
  /// Arrays for this execution: those of the last one where they fit and
  /// nothing but this holds them any more (their old values are all
  /// overwritten), else new ones. False when memory ran out.
  bool Allocate(int precision, bool jacobian, vtkIdType points);

  template <typename Real>
  MeasureArrays<Real> Pointers() const
  {
    const auto pointer = [](vtkDataArray* array)
    { return array ? static_cast<Real*>(array->GetVoidPointer(0)) : nullptr; };
    return { pointer(this->Magnitude), pointer(this->Determinant), pointer(this->Growth),
      pointer(this->Jacobian) };
  }

  void AddTo(vtkPointData* pointData) const;

  vtkSmartPointer<vtkDataArray> Magnitude;
  vtkSmartPointer<vtkDataArray> Determinant;
  vtkSmartPointer<vtkDataArray> Growth;
  vtkSmartPointer<vtkDataArray> FoldMask;
  vtkSmartPointer<vtkDataArray> Jacobian; // null unless requested
};
}

#endif
