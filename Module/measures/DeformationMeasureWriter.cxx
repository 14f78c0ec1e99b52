#include "DeformationMeasureWriter.h"

namespace deformcast
{
namespace
{
// One loop per output, each over values of the row in cache: an output
// that is off is one skipped loop, and each loop vectorises on its own (the
// fold mask apart from the others, as SSE2 cannot narrow a 64-bit
// comparison mask to a byte inside a vectorised loop; AVX2 can).
template <typename Real>
DEFORMCAST_VECTORISED void WriteMagnitude(const double* __restrict x, const double* __restrict y,
  const double* __restrict z, int length, Real* __restrict magnitude)
{
  for (int i = 0; i < length; ++i)
  {
    magnitude[i] = static_cast<Real>(glm::length(glm::dvec3(x[i], y[i], z[i])));
  }
}

template <typename Real>
DEFORMCAST_VECTORISED void WriteDeterminant(
  const double* __restrict determinantMinusOne, int length, Real* __restrict determinant)
{
  for (int i = 0; i < length; ++i)
  {
    determinant[i] = static_cast<Real>(1.0 + determinantMinusOne[i]);
  }
}

template <typename Real>
DEFORMCAST_VECTORISED void WriteGrowth(
  const double* __restrict determinantMinusOne, int length, double sign, Real* __restrict growth)
{
  for (int i = 0; i < length; ++i)
  {
    growth[i] =
      static_cast<Real>(sign * deformcast::growthFromDeterminantMinusOne(determinantMinusOne[i]));
  }
}

// log1p has no vector form the compiler may use here: a scalar loop.
template <typename Real>
void WriteLogDeterminant(
  const double* __restrict determinantMinusOne, int length, Real* __restrict logDeterminant)
{
  for (int i = 0; i < length; ++i)
  {
    logDeterminant[i] =
      static_cast<Real>(deformcast::logDeterminantFromDeterminantMinusOne(determinantMinusOne[i]));
  }
}

DEFORMCAST_VECTORISED void WriteFoldMask(
  const double* __restrict determinantMinusOne, int length, unsigned char* __restrict foldMask)
{
  for (int i = 0; i < length; ++i)
  {
    foldMask[i] = deformcast::isFolded(determinantMinusOne[i]) ? 1 : 0;
  }
}
}

template <typename Real>
void WriteRowMeasures(const MeasureArrays<Real>& arrays, vtkIdType firstPoint,
  const double* const (&displacement)[3], const double* determinantMinusOne, int length,
  double growthSign)
{
  if (arrays.Magnitude)
  {
    WriteMagnitude(
      displacement[0], displacement[1], displacement[2], length, arrays.Magnitude + firstPoint);
  }
  if (arrays.Determinant)
  {
    WriteDeterminant(determinantMinusOne, length, arrays.Determinant + firstPoint);
  }
  if (arrays.Growth)
  {
    WriteGrowth(determinantMinusOne, length, growthSign, arrays.Growth + firstPoint);
  }
  if (arrays.LogDeterminant)
  {
    WriteLogDeterminant(determinantMinusOne, length, arrays.LogDeterminant + firstPoint);
  }
  if (arrays.FoldMask)
  {
    WriteFoldMask(determinantMinusOne, length, arrays.FoldMask + firstPoint);
  }
}

template void WriteRowMeasures(
  const MeasureArrays<float>&, vtkIdType, const double* const (&)[3], const double*, int, double);
template void WriteRowMeasures(
  const MeasureArrays<double>&, vtkIdType, const double* const (&)[3], const double*, int, double);
}
