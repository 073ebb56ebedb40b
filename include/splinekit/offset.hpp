// SPDX-License-Identifier: MIT
#pragma once
// Offset curves of planar curves: a cubic B-spline within a tolerance of the exact offset
// C(u) + d N(u), refused where |d| reaches the radius of curvature.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/offset.hpp>
#include <splinekit/error.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

/// An offset curve and the error it reached.
template <std::floating_point Real>
struct offset_result {
  bspline<Real> curve;  ///< cubic, on the base curve's domain (same parameter)
  Real error;           ///< max |curve(u) - O(u)| at the dense samples (<= the tolerance)
  std::size_t spans;    ///< Hermite spans of the fit
};

/// The offset of a planar curve s (bspline, nurbs, bezier, ppoly; dim() == 2) at signed
/// distance d to the left of its direction of travel (N = T turned by +90 degrees: for a
/// counter-clockwise circle of radius R, d > 0 gives radius R - d), approximated by a cubic
/// B-spline with the same parameter: over each Bézier piece of s, cubic Hermite spans of the
/// exact offset O(u) = s(u) + d N(u), O'(u) = s'(u) (1 - d kappa(u)), halved until the error
/// |F(u) - O(u)| at 32 samples per span is <= tolerance (so spans get shorter where the
/// curvature is high). The result is C1 inside each piece of s (triple knots between spans,
/// with one copy removed where exact to rounding) and as continuous as the offset at the
/// pieces' joints. `error` is the parametric distance measured on the final curve at those
/// samples; the distance to the exact offset curve is no larger.
/// Policy: no self-intersection trimming. Where 1 - d kappa(u) <= 0 at one of the dense samples
/// (128 per piece, plus the fit's), the offset would fold back (a cusp or a loop) and the call
/// fails.
/// @throws invalid_input  dim() != 2, tolerance not positive, |d| >= the radius of curvature
///         at u (the message gives u and the radius), a zero-speed point.
/// @throws numerical_error  the tolerance is not reached after 40 halvings (e.g. below rounding).
/// Reference: Elber, Lee, Kim, "Comparing offset curve approximation methods", IEEE CG&A 17
/// (1997) — the interpolation family; Farouki & Neff (1990) for the cusp condition.
template <class S>
[[nodiscard]] auto offset(const S& s, double distance, double tolerance) {
  using Real = std::remove_cvref_t<decltype(s.domain().lo)>;
  static_assert(std::floating_point<Real>, "offset needs a floating-point curve");
  if (s.dim() != 2)
    throw invalid_input(detail::cat("offset: the curve is ", s.dim(), "-D; offsets are planar"));
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw invalid_input(detail::cat("offset: tolerance = ", tolerance, " must be positive"));
  if (!std::isfinite(distance))
    throw invalid_input(detail::cat("offset: distance = ", distance, " is not finite"));
  const auto pieces = s.bezier_segments();
  auto [fit, spans] = detail::offset_fit<Real>(pieces, Real(distance), Real(tolerance));
  // one knot copy off where the spans join with C1 (exact to rounding: the shared tangent)
  Real size = 0;
  for (const Real v : fit.control_points()) size = std::max(size, std::fabs(v));
  const Real tol = 16 * std::numeric_limits<Real>::epsilon() * size;
  const std::vector<Real> bp = fit.breakpoints();
  for (std::size_t i = 1; i + 1 < bp.size(); ++i) fit = fit.remove_knot(bp[i], 1, tol).curve;
  const Real err = detail::offset_error<Real>(pieces, fit, Real(distance));
  return offset_result<Real>{std::move(fit), err, spans};
}

}  // namespace splinekit
