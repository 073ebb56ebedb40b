// SPDX-License-Identifier: MIT
#pragma once
// Storage whose growth does not write: a std::vector whose resize(n) default-initializes new
// elements (for double and float: leaves them unwritten) instead of zero-filling them, so
// that a constructor which writes every value anyway, possibly with streaming stores, does
// not first pay a fill that reads every line of the array into the caches. Large arrays go on
// transparent huge pages (memory.hpp's one threshold): a fresh 320 MB coefficient array
// otherwise costs ~80k first-touch page faults (on the benchmark VM ~10 us each, 0.9 s for a
// 10^7-point cubic spline whose solve takes 0.07 s). Not API.

#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <splinekit/detail/memory.hpp>
#include <type_traits>
#include <utility>
#include <vector>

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

  /// Huge-page storage for large arrays (wants_huge_pages), std::allocator's for the rest.
  [[nodiscard]] static bool huge(std::size_t n) noexcept {
    return wants_huge_pages(n * sizeof(T)) && alignof(T) <= huge_page_bytes;
  }
  [[nodiscard]] T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    if (!huge(n)) return std::allocator<T>::allocate(n);
    return static_cast<T*>(allocate_huge(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (!huge(n)) {
      std::allocator<T>::deallocate(p, n);
      return;
    }
    free_huge(p, n * sizeof(T));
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
