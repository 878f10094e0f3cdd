// An allocator for large flat arrays: the static search structures' and the
// advancing front's per-face arrays (with plain vectors, page faults are a
// visible share of a large run; docs/design.md, "Segment tree", and
// docs/parallel.md, "Meshing in parts", have the figures).
//
// A segment tree over a million cells is large and read at random: with
// 4 KB pages nearly every query step also misses the TLB, and building it
// touches tens of thousands of fresh pages, each a page fault (a large share
// of the build time). Arrays of 4 MB or more are therefore aligned to 2 MB
// and, on Linux, marked for transparent huge pages (madvise; a no-op where the
// kernel has them off). Smaller arrays, and other systems, use plain operator
// new.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace arm
{

template <class T>
struct LargeArrayAllocator
{
  using value_type = T;

  LargeArrayAllocator() = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept
  {
  }

  static constexpr std::size_t HugePage = std::size_t(2) << 20;
  static constexpr std::size_t Threshold = std::size_t(4) << 20;

  static std::size_t rounded(std::size_t bytes) { return (bytes + HugePage - 1) / HugePage * HugePage; }

  T* allocate(std::size_t n)
  {
    if (n > static_cast<std::size_t>(-1) / sizeof(T))
    {
      throw std::bad_array_new_length();
    }
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__)
    if (bytes >= Threshold)
    {
      // The aligned operator new (not aligned_alloc), so that a program that
      // replaces the global allocation functions, as the benchmarks do to
      // count memory, sees these arrays too.
      void* p = ::operator new(rounded(bytes), std::align_val_t(HugePage));
#if defined(MADV_HUGEPAGE)
      madvise(p, rounded(bytes), MADV_HUGEPAGE);
#endif
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__)
    if (n * sizeof(T) >= Threshold)
    {
      ::operator delete(p, std::align_val_t(HugePage));
      return;
    }
#endif
    ::operator delete(p);
  }

  template <class U>
  bool operator==(const LargeArrayAllocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const LargeArrayAllocator<U>&) const noexcept
  {
    return false;
  }
};

template <class T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

/// Marks the whole 2 MB pages of [data, data + bytes) for transparent huge
/// pages, where bytes is 4 MB or more (Linux; a no-op elsewhere). Worth it
/// only on memory not yet touched: the pages faulted in afterwards are huge.
inline void adviseHugePages(void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t page = std::size_t(2) << 20;
  if (data == nullptr || bytes < (std::size_t(4) << 20))
  {
    return;
  }
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + page - 1) / page * page;
  const std::uintptr_t end = (first + bytes) / page * page;
  if (end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

/// Reserves room for `n` elements in a vector of any allocator (the mesh's
/// own arrays stay plain std::vector, the type callers see), with the part
/// not yet used advised for huge pages (adviseHugePages).
template <class T, class A>
void reserveLarge(std::vector<T, A>& v, std::size_t n)
{
  if (n <= v.capacity())
  {
    return;
  }
  v.reserve(n);
  adviseHugePages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}

/// Frees a vector's memory: `v = {}` and `v.clear()` keep the capacity.
template <class V>
void release(V& v)
{
  V().swap(v);
}

} // namespace arm
