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
/// Which outputs one execution computes (vtkDeformationMeasures' switches).
struct MeasureSelection
{
  bool Magnitude = true;
  bool Determinant = true;
  bool Growth = true;
  bool LogDeterminant = false;
  bool FoldMask = true;
  bool Jacobian = false;
  bool NonDiffeomorphicVolume = false;
};

/// One execution's output arrays: null where that output is off.
struct MeasureOutputs
{
  /// Arrays for the outputs in @a selection: those of the last execution
  /// where they fit and nothing but this holds them any more (their old
  /// values are all overwritten), else new ones; the others are let go.
  /// False when memory ran out.
  bool Allocate(int precision, const MeasureSelection& selection, vtkIdType points);

  template <typename Real>
  MeasureArrays<Real> Pointers() const
  {
    const auto pointer = [](vtkDataArray* array)
    { return array ? static_cast<Real*>(array->GetVoidPointer(0)) : nullptr; };
    return { pointer(this->Magnitude), pointer(this->Determinant), pointer(this->Growth),
      pointer(this->LogDeterminant), pointer(this->Jacobian),
      this->FoldMask ? static_cast<unsigned char*>(this->FoldMask->GetVoidPointer(0)) : nullptr };
  }

  void AddTo(vtkPointData* pointData) const;

  vtkSmartPointer<vtkDataArray> Magnitude;
  vtkSmartPointer<vtkDataArray> Determinant;
  vtkSmartPointer<vtkDataArray> Growth;
  vtkSmartPointer<vtkDataArray> LogDeterminant;
  vtkSmartPointer<vtkDataArray> FoldMask;
  vtkSmartPointer<vtkDataArray> Jacobian;
  vtkSmartPointer<vtkDataArray> NonDiffeomorphicVolume;
};
}

#endif
