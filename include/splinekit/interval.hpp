// SPDX-License-Identifier: MIT
#pragma once
// interval<Real>: a closed parameter range such as a curve's domain, and the policy that says
// what evaluation does with a parameter outside it.

namespace splinekit {

/// A closed interval [lo, hi] of parameters.
template <class Real>
struct interval {
  Real lo;
  Real hi;
  /// True when lo <= t <= hi (false for NaN).
  [[nodiscard]] constexpr bool contains(const Real& t) const { return lo <= t && t <= hi; }
  [[nodiscard]] constexpr Real length() const { return hi - lo; }
  friend bool operator==(const interval&, const interval&) = default;
};

/// What evaluation does with a parameter outside `domain()`.
/// `error` (the default) throws out_of_domain; `clamp` evaluates at the nearest end;
/// `extrapolate` continues the first or last polynomial piece; `periodic` wraps u into
/// [lo, hi) by the period hi - lo (hi itself maps to lo, so values and every derivative are
/// periodic functions of u; docs/periodic.md). A parameter that is not
/// finite (NaN, +inf or -inf) always throws out_of_domain, whatever the policy: clamp does
/// not map +-inf to an end (checked for every curve form by fuzz_eval and robust_domain).
enum class boundary { error, clamp, extrapolate, periodic };

}  // namespace splinekit
