// SPDX-License-Identifier: MIT
#pragma once
// Storage whose growth does not write: a std::vector whose resize(n) default-initializes new
// elements (for double and float: leaves them unwritten) instead of zero-filling them, so
// that a constructor which writes every value anyway, possibly with streaming stores, does
// not first pay a fill that reads every line of the array into the caches. Arrays of 16 MB
// and more are aligned to 2 MB and, on Linux, advised to use transparent huge pages: a fresh
// 320 MB coefficient array otherwise costs ~80k first-touch page faults (on the benchmark
// VM ~10 us each, 0.9 s for a 10^7-point cubic spline whose solve takes 0.07 s). Not API.

#include <cstddef>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace splinekit::detail {

/// std::allocator whose construct() without arguments default-initializes.
template <class T>
struct default_init_allocator : std::allocator<T> {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = default_init_allocator<U>;
  };
  default_init_allocator() noexcept = default;
  template <class U>
  default_init_allocator(const default_init_allocator<U>&) noexcept {}

  static constexpr std::size_t huge_page = std::size_t{2} << 20;
  static constexpr std::size_t huge_from = 8 * huge_page;  // bytes

  [[nodiscard]] T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_from || alignof(T) > huge_page) return std::allocator<T>::allocate(n);
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
#if defined(_MSC_VER)
    void* p = _aligned_malloc(rounded, huge_page);
#else
    void* p = std::aligned_alloc(huge_page, rounded);
#endif
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    (void)madvise(p, rounded, MADV_HUGEPAGE);  // advice only
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < huge_from || alignof(T) > huge_page) {
      std::allocator<T>::deallocate(p, n);
      return;
    }
#if defined(_MSC_VER)
    _aligned_free(p);
#else
    std::free(p);
#endif
  }

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    std::construct_at(p, std::forward<A>(a)...);
  }
};

/// A vector whose resize(n) leaves new floating-point elements unwritten: every element
/// must be assigned before it is read. resize(n, value) and the other members fill as usual.
template <class T>
using uninit_vector = std::vector<T, default_init_allocator<T>>;

}  // namespace splinekit::detail
