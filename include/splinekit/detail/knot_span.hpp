// SPDX-License-Identifier: MIT
#pragma once
// The knot-span rule, written once: knot_vector::find_span, ppoly::find_segment and
// knot_interval (basis functions on a raw knot sequence) all locate u through span_between.

#include <algorithm>
#include <cstddef>
#include <span>

namespace splinekit::detail {

/// For a non-decreasing t and non-empty intervals `first` <= `last` (t_first < t_{first+1},
/// t_last < t_{last+1}): the interval k in [first, last] with t_k <= u < t_{k+1}, always
/// non-empty. Intervals are half-open except the last, which is closed at t_{last+1}; below
/// t_first the first and above t_{last+1} (or for NaN) the last is returned. O(log n).
template <class Real>
[[nodiscard]] std::size_t span_between(std::span<const Real> t, std::size_t first, std::size_t last,
                                       const Real& u) {
  if (!(u < t[last + 1])) return last;
  const auto begin = t.begin() + static_cast<std::ptrdiff_t>(first) + 1;
  const auto end = t.begin() + static_cast<std::ptrdiff_t>(last) + 1;
  // The first knot above u ends the interval holding u; equal knots before it are skipped, so
  // the interval found is never empty.
  return static_cast<std::size_t>(std::upper_bound(begin, end, u) - t.begin()) - 1;
}

/// The first non-empty interval [t_k, t_{k+1}) with k >= from, or t.size() if there is none.
template <class Real>
[[nodiscard]] std::size_t first_nonempty_from(std::span<const Real> t, std::size_t from) {
  for (std::size_t k = from; k + 1 < t.size(); ++k)
    if (t[k] < t[k + 1]) return k;
  return t.size();
}

/// The last non-empty interval [t_k, t_{k+1}) with k + 1 <= to, or t.size() if there is none.
template <class Real>
[[nodiscard]] std::size_t last_nonempty_to(std::span<const Real> t, std::size_t to) {
  if (t.size() < 2) return t.size();
  for (std::size_t k = std::min(to, t.size() - 1); k > 0; --k)
    if (t[k - 1] < t[k]) return k - 1;
  return t.size();
}

}  // namespace splinekit::detail
