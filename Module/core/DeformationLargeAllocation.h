/**
 * @file DeformationLargeAllocation.h
 * @brief Memory for arrays that are written whole once (the measures'
 * outputs, their slice-sized scratch buffers, fields read from MetaImage
 * files), on 2 MiB pages where Linux has them (private to the module).
 */
#ifndef DeformationLargeAllocation_h
#define DeformationLargeAllocation_h

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace deformcast
{
/// Null when the memory cannot be had; release it with free().
void* AllocateLarge(size_t bytes);

/// Scratch buffers of slice size get AllocateLarge's huge pages too.
template <typename T>
struct LargeAllocator
{
  using value_type = T;

  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t count)
  {
    if (void* memory = AllocateLarge(count * sizeof(T)))
    {
      return static_cast<T*>(memory);
    }
    throw std::bad_alloc();
  }

  void deallocate(T* memory, std::size_t) noexcept { std::free(memory); }

  friend bool operator==(const LargeAllocator&, const LargeAllocator&) { return true; }
  friend bool operator!=(const LargeAllocator&, const LargeAllocator&) { return false; }
};

template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;
}

#endif
