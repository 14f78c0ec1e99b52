#include "DeformationLargeAllocation.h"

#include <algorithm>

#if defined(__linux__)
#include <sys/mman.h> // madvise
#endif

namespace deformcast
{
// Outputs and buffers that are written whole once pay for their first-touch
// page faults, and with 4 KiB pages they cost more than the measures themselves
// (0.25 s for the 92 MB output of a 181 x 217 x 181 grid in a virtual
// machine, against 6 ms with 2 MiB pages). Large arrays are therefore placed
// on 2 MiB boundaries and advised as transparent huge pages where Linux has
// them. The memory is released with free(), as VTK_DATA_ARRAY_FREE expects.
void* AllocateLarge(size_t bytes)
{
#if defined(__linux__)
  constexpr size_t hugePage = size_t(2) << 20;
  if (bytes >= hugePage)
  {
    const size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
    if (void* memory = std::aligned_alloc(hugePage, rounded))
    {
      madvise(memory, rounded, MADV_HUGEPAGE);
      return memory;
    }
  }
#endif
  return std::malloc(std::max<size_t>(bytes, 1));
}
}
