// SPDX-License-Identifier: MIT
#pragma once
// Storage whose growth does not write: a std::vector whose resize(n) default-initializes new
// elements (for double and float: leaves them unwritten) instead of zero-filling them, so
// that a constructor which writes every value anyway, possibly with streaming stores, does
// not first pay a fill that reads every line of the array into the caches. Not API.

#include <memory>
#include <new>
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
