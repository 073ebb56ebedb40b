// SPDX-License-Identifier: MIT
#pragma once
// Circular arcs, ellipses and elliptic arcs of any sweep as exact quadratic NURBS, in 2-D and
// on planes in any dimension (The NURBS Book, sec. 7.5, A7.1).

#include <array>
#include <span>
#include <splinekit/detail/conics.hpp>
#include <splinekit/nurbs.hpp>

namespace splinekit {

/// The elliptic arc C(θ) = center + cos θ U + sin θ V for θ from `start` to `end` (end < start:
/// clockwise; |end - start| <= one turn), U and V two independent vectors (conjugate
/// semi-diameters; perpendicular ones are the semi-axes) in any dimension >= 2, as a quadratic
/// NURBS on [0, 1] with 1-4 pieces of at most 90 degrees (knots doubled between pieces; the
/// middle weight of each piece is cos(dθ / 2)). The curve is the ellipse exactly: only the
/// control points and weights round (cos, sin; exact at multiples of 90 degrees with
/// angle_unit::degrees). The parameter is not the angle θ (except at the piece ends).
/// Floating point only: the weights are irrational in general.
/// @throws invalid_input  sizes differ, a non-finite value, a zero or too large sweep.
///
///     std::vector<double> o{0, 0, 0}, u{2, 0, 0}, v{0, 0, 1};
///     auto e = splinekit::elliptic_arc<double>(o, u, v, 0, 180, splinekit::angle_unit::degrees);
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., A7.1 (MakeNurbsCircle).
template <std::floating_point Real>
[[nodiscard]] nurbs<Real> elliptic_arc(std::span<const Real> center, std::span<const Real> u,
                                       std::span<const Real> v, Real start, Real end,
                                       angle_unit unit = angle_unit::radians) {
  return detail::elliptic_arc(center, u, v, start, end, unit);
}

/// A circular arc of radius r on the plane through `center` spanned by the directions x and y
/// (any dimension; y is made orthogonal to x, both normalized): θ = 0 points along x, θ = 90°
/// along y. Otherwise as elliptic_arc.
/// @throws invalid_input  r not positive, x zero, y parallel to x, and as elliptic_arc.
template <std::floating_point Real>
[[nodiscard]] nurbs<Real> circular_arc(std::span<const Real> center, std::span<const Real> x,
                                       std::span<const Real> y, Real r, Real start, Real end,
                                       angle_unit unit = angle_unit::radians) {
  const auto [u, v] = detail::circle_frame(x, y, r);
  return detail::elliptic_arc<Real>(center, u, v, start, end, unit);
}

/// A circular arc in the plane, counter-clockwise from `start` to `end` (clockwise if end <
/// start), radius r about center.
template <std::floating_point Real>
[[nodiscard]] nurbs<Real> circular_arc(std::array<Real, 2> center, Real r, Real start, Real end,
                                       angle_unit unit = angle_unit::radians) {
  const std::array<Real, 2> x{1, 0}, y{0, 1};
  return circular_arc<Real>(std::span<const Real>(center), std::span<const Real>(x),
                            std::span<const Real>(y), r, start, end, unit);
}

/// An arc of the ellipse in the plane with semi-axes rx (along the direction at angle
/// `rotation`) and ry, from parametric angle `start` to `end` (C = center + rx cos θ e1 +
/// ry sin θ e2); `rotation` in the same unit.
/// @throws invalid_input  rx or ry not positive and finite, and as elliptic_arc.
template <std::floating_point Real>
[[nodiscard]] nurbs<Real> ellipse_arc(std::array<Real, 2> center, Real rx, Real ry, Real rotation,
                                      Real start, Real end, angle_unit unit = angle_unit::radians) {
  for (const Real r : {rx, ry})
    if (!(r > 0) || !std::isfinite(r))
      throw invalid_input(detail::cat("ellipse: semi-axis = ", r, " must be positive and finite"));
  const auto [c, s] = detail::cos_sin(rotation, unit);
  const std::array<Real, 2> u{rx * c, rx * s}, v{-ry * s, ry * c};
  return detail::elliptic_arc<Real>(std::span<const Real>(center), std::span<const Real>(u),
                                    std::span<const Real>(v), start, end, unit);
}

/// The whole ellipse (4 quarter pieces, starting at the end of the rx axis).
template <std::floating_point Real>
[[nodiscard]] nurbs<Real> ellipse(std::array<Real, 2> center, Real rx, Real ry, Real rotation = 0,
                                  angle_unit unit = angle_unit::radians) {
  const Real full = unit == angle_unit::degrees ? Real(360) : 2 * std::numbers::pi_v<Real>;
  return ellipse_arc<Real>(center, rx, ry, rotation, Real(0), full, unit);
}

}  // namespace splinekit
