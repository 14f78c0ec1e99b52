/**
 * @file DeformationFieldValues.h
 * @brief How the measures' derivative stages read a displacement array: as
 * raw values of its own type, one 3-component tuple at a time (private to
 * the module).
 */
#ifndef DeformationFieldValues_h
#define DeformationFieldValues_h

#include "vtkAOSDataArrayTemplate.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkTypeList.h"

#include <glm/glm.hpp>

namespace deformcast
{
// Raw pointer access for every numeric value type; other layouts are copied
// into a double array first (see RunOnRawValues).
using RawDisplacementArrays = vtkTypeList::Unique<vtkTypeList::Create<vtkAOSDataArrayTemplate<char>,
  vtkAOSDataArrayTemplate<signed char>, vtkAOSDataArrayTemplate<unsigned char>,
  vtkAOSDataArrayTemplate<short>, vtkAOSDataArrayTemplate<unsigned short>,
  vtkAOSDataArrayTemplate<int>, vtkAOSDataArrayTemplate<unsigned int>,
  vtkAOSDataArrayTemplate<long>, vtkAOSDataArrayTemplate<unsigned long>,
  vtkAOSDataArrayTemplate<long long>, vtkAOSDataArrayTemplate<unsigned long long>,
  vtkAOSDataArrayTemplate<float>, vtkAOSDataArrayTemplate<double>>>::Result;

/// Calls @a worker(values) with a pointer to the interleaved values of
/// @a displacement, in their own type where it has a raw layout.
template <typename Worker>
void RunOnRawValues(vtkDataArray* displacement, const Worker& worker)
{
  const auto withValues = [&worker](auto* array) { worker(array->GetPointer(0)); };
  if (!vtkArrayDispatch::DispatchByArray<RawDisplacementArrays>::Execute(displacement, withValues))
  {
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(displacement);
    withValues(copy.Get());
  }
}

template <typename T>
glm::dvec3 ReadVector(const T* components)
{
  return glm::dvec3(static_cast<double>(components[0]), static_cast<double>(components[1]),
    static_cast<double>(components[2]));
}

template <typename T>
glm::dvec3 ReadTuple(const T* values, vtkIdType tuple)
{
  return ReadVector(values + 3 * tuple);
}

inline void WriteTuple(const glm::dvec3& vector, double* tuple)
{
  tuple[0] = vector.x;
  tuple[1] = vector.y;
  tuple[2] = vector.z;
}
}

#endif
