// SPDX-License-Identifier: MIT
#pragma once
// The construction-side rule of ppoly.hpp that makes an interpolant return its last key
// exactly (issue 19). Not API.
//
// At keys x_0..x_{n-1} a segment is evaluated at its own left end, s = 0, which gives its
// constant coefficient: the data, exactly. The last key x_n is the right end of the last
// segment, s = h = x_n - x_{n-1}, where Horner's rule rounds (a Catmull-Rom spline gave
// {2, 3.3e-16} for the key {2, 0}). No choice of that segment's coefficients can repair this
// in general: Horner's last step is a_0 + t with a_0 = y_{n-1} fixed, and for about a fifth
// of random data no double t (and no product r * h) makes it round to y_n (measured on 10^5
// random Hermite segments: 10% have no such t at all, 13% more no such product). So an
// interpolant's ppoly carries its last segment's Taylor expansion at x_n as well, with the
// key itself as the constant coefficient: ppoly::eval and the batch evaluators use it from
// x_n on (at x_n itself: s = 0, the key exactly; beyond it, for extrapolation: the same
// polynomial, expanded about x_n).

#include <cstddef>
#include <span>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>

namespace splinekit::detail {

/// Sets p's end expansion: its last segment's Taylor coefficients at x_n (repeated synthetic
/// division, as ppoly::split shifts a segment; exact for exact Real), the constant ones
/// replaced by y, the last key's dim() values.
template <scalar Real>
void pin_last_key(ppoly<Real>& p, std::span<const Real> y) {
  const std::size_t k = p.segments() - 1, o = p.order_, d = p.dim_;
  const Real h = p.x_[k + 1] - p.x_[k];
  typename ppoly<Real>::storage t(p.c_.begin() + static_cast<std::ptrdiff_t>(k * o * d),
                                  p.c_.begin() + static_cast<std::ptrdiff_t>((k + 1) * o * d));
  for (std::size_t c = 0; c < d; ++c)
    for (std::size_t r = 0; r < o; ++r)
      for (std::size_t j = o - 1; j > r; --j) t[(j - 1) * d + c] += h * t[j * d + c];
  for (std::size_t c = 0; c < d; ++c) t[c] = y[c];
  for (const Real& v : t)
    if (!is_finite(v)) return;  // a segment whose expansion at x_n overflows keeps the old rule
  p.tail_ = std::move(t);
}

/// p's end expansion (empty: p has none, its last segment serves x_n as well).
template <scalar Real>
[[nodiscard]] std::span<const Real> end_expansion(const ppoly<Real>& p) noexcept {
  return p.tail_;
}

}  // namespace splinekit::detail
