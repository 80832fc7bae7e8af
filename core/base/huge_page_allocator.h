// An allocator for the engine's large arrays that asks the kernel for huge pages.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace gdch {

/// std::allocator for small blocks; a block of at least kMinBytes (half a huge page) is
/// rounded up to whole huge pages, aligned to one and advised as such (Linux, transparent
/// huge pages in `madvise` mode, the common default). The first touch of a fresh 4 KiB page
/// costs microseconds in a virtual machine, and the tree's edge arrays are tens of MiB written
/// once: with 2 MiB pages the faults are 512 times fewer. Elsewhere, or when the kernel
/// declines, it behaves as std::allocator.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHugePageBytes = size_t{2} << 20;
  /// Smaller blocks take ordinary pages: rounding them up would waste more than half.
  static constexpr size_t kMinBytes = kHugePageBytes / 2;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kMinBytes) return static_cast<T*>(::operator new(bytes));
    // whole huge pages, so the advice covers the block and nothing else
    const size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* p = std::aligned_alloc(kHugePageBytes, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (n * sizeof(T) < kMinBytes)
      ::operator delete(p);
    else
      std::free(p);
  }
  /// Default-initialises (for float: leaves unwritten) what resize() adds, so a table that
  /// threads fill is first touched, and its pages faulted in, by those threads; every element
  /// must be written before it is read.
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const {
    return false;
  }
};

}  // namespace gdch
