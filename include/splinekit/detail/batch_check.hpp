// SPDX-License-Identifier: MIT
#pragma once
// The per-block parameter check of batch evaluation (batch_kernels.hpp, and
// uniform_cubic_spline's batch eval, which needs nothing else of the batch engine). Not API.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/scalar.hpp>

namespace splinekit::detail {

/// The error of check_block: u[i] is not finite, or outside the domain (the message names
/// both). Out of line and cold, so that the dispatched kernels (dispatch.hpp: `flatten`
/// inlines everything else) do not carry a copy of the formatting code each.
template <std::floating_point Real>
[[noreturn]] SPLINEKIT_COLD void throw_bad_parameter(Real v, std::size_t i, interval<Real> dom) {
  if (!detail::is_finite(v)) throw out_of_domain(detail::cat("u[", i, "] = ", v, " is not finite"));
  throw out_of_domain(
      detail::cat("u[", i, "] = ", v, " is outside the domain [", dom.lo, ", ", dom.hi, "]"));
}

/// Checks a block against the domain and the policy (NaN always throws). Returns the
/// parameters to use: u itself, or a clamped copy in `tmp`. `sorted` says whether they are
/// non-decreasing (also across from the previous block's last value, `prev`).
template <std::floating_point Real>
const Real* wrap_block(const Real* u, std::size_t m, interval<Real> dom, Real* tmp,
                       std::size_t offset, bool& sorted);

template <std::floating_point Real>
const Real* check_block(const Real* u, std::size_t m, interval<Real> dom, boundary policy,
                        Real* tmp, std::size_t offset, bool& sorted) {
  if (policy == boundary::periodic) return wrap_block(u, m, dom, tmp, offset, sorted);
  // First one compare per value: !(u[i] >= u[i-1]) is also true next to a NaN, so a block
  // that passes is non-decreasing and NaN-free (u[0] included when m > 1), and lies in the
  // domain exactly when its ends do. Other blocks check every value. 64-bit flags, the width
  // of a double's compare mask, so the loops vectorize without packing masks.
  std::uint64_t down = 0;
  for (std::size_t i = 1; i < m; ++i) down |= static_cast<std::uint64_t>(!(u[i] >= u[i - 1]));
  sorted = down == 0;
  std::uint64_t outside = 0;
  if (sorted) {
    outside = static_cast<std::uint64_t>(!(u[0] >= dom.lo)) |
              static_cast<std::uint64_t>(!(u[m - 1] <= dom.hi));
  } else {
    for (std::size_t i = 0; i < m; ++i)
      outside |= static_cast<std::uint64_t>(!(u[i] >= dom.lo)) |
                 static_cast<std::uint64_t>(!(u[i] <= dom.hi));
  }
  if (outside == 0) return u;
  bool clamp = false;
  for (std::size_t i = 0; i < m; ++i) {
    if (dom.contains(u[i])) continue;
    if (!detail::is_finite(u[i]) || policy == boundary::error)
      throw_bad_parameter(u[i], offset + i, dom);
    clamp = clamp || policy == boundary::clamp;
  }
  if (!clamp) return u;
  for (std::size_t i = 0; i < m; ++i) tmp[i] = std::clamp(u[i], dom.lo, dom.hi);
  return tmp;  // clamping keeps the order: `sorted` stays valid
}

/// boundary::periodic: every parameter wrapped into [lo, hi) (wrap_periodic) before the
/// kernels see it, in `tmp` when any moves; `sorted` is that of the wrapped values.
template <std::floating_point Real>
const Real* wrap_block(const Real* u, std::size_t m, interval<Real> dom, Real* tmp,
                       std::size_t offset, bool& sorted) {
  bool moved = false;
  for (std::size_t i = 0; i < m; ++i) {
    if (dom.lo <= u[i] && u[i] < dom.hi) continue;
    if (!detail::is_finite(u[i]))
      throw out_of_domain(detail::cat("u[", offset + i, "] = ", u[i], " is not finite"));
    moved = true;
  }
  const Real* v = u;
  if (moved) {
    for (std::size_t i = 0; i < m; ++i) tmp[i] = wrap_periodic(u[i], dom);
    v = tmp;
  }
  sorted = true;
  for (std::size_t i = 1; i < m; ++i) sorted = sorted && v[i] >= v[i - 1];
  return v;
}

}  // namespace splinekit::detail
