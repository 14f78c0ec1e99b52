#include "DeformationMeasureWriter.h"

namespace deformcast
{
// Apart from the measures: SSE2 cannot narrow a 64-bit comparison mask to a
// byte inside a vectorised loop (AVX2 can).
DEFORMCAST_VECTORISED void WriteFoldMask(
  const double* determinantMinusOne, int length, unsigned char* foldMask)
{
  for (int i = 0; i < length; ++i)
  {
    foldMask[i] = deformcast::isFolded(determinantMinusOne[i]) ? 1 : 0;
  }
}
}
