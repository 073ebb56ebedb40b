// SPDX-License-Identifier: MIT
#pragma once
// Geometry on bspline_surface / nurbs_surface: the global closest point, surface-line
// intersection points and surface-plane intersection curves (polylines on the surface, or
// cubic B-splines fitted through them within a tolerance). Algorithms in
// detail/surface_geometry.hpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/surface_mesh.hpp>
#include <vector>

namespace splinekit {

/// A point of a surface found by closest_point or intersect_line.
template <std::floating_point Real>
struct surface_hit {
  Real u = 0, v = 0;
  std::vector<Real> point;  ///< S(u, v)
  Real distance = 0;        ///< closest_point: |S(u, v) - p|
  Real t = 0;  ///< intersect_line: the signed distance along the line, S = origin + t d/|d|
};

/// An intersection curve as a polyline on the surface: the (u, v) and the points of its
/// vertices; `closed` when it returns to its start (the last vertex then repeats the first).
template <std::floating_point Real>
struct surface_polyline {
  std::vector<std::array<Real, 2>> parameters;
  std::vector<std::array<Real, 3>> points;
  bool closed = false;
};

/// The point of s nearest to p (p: s.dim() values), over the whole domain: seeds from a grid
/// of (samples + 1)^2 points on every Bézier patch, the best few refined by Newton's method
/// on Su.(S - p) = Sv.(S - p) = 0 (The NURBS Book sec. 6.1) with the iterate clamped to the
/// domain; the nearest result wins. A minimum on the boundary is found by the clamping.
/// Global within the seed grid's resolution: a dip narrower than a grid cell can be missed.
/// @throws invalid_input  p of the wrong size or not finite, samples < 1.
template <surface_form Surface, std::floating_point Real>
[[nodiscard]] surface_hit<Real> closest_point(const Surface& s, std::span<const Real> p,
                                              int samples = 8);

/// Every point where the line through origin along direction meets the 3-D surface s: seeds
/// where the line crosses a tessellation of s (at 1e-3 of its size), each refined by Newton's
/// method on S(u, v) - origin - t d = 0 with d = direction / |direction|, so each hit's t is
/// its signed distance from origin along the line; duplicates (seams, shared triangle edges)
/// merged. Sorted by t. Points converge to rounding (|S - L| <= 1e-11 of the size). A line
/// that enters the surface by less than the seeding tessellation's tolerance (nearly
/// tangent) may be missed; a tangent touch may be missed or reported once.
/// @throws invalid_input  s.dim() != 3, a zero or non-finite direction.
template <surface_form Surface, std::floating_point Real>
[[nodiscard]] std::vector<surface_hit<Real>> intersect_line(const Surface& s,
                                                            const std::array<Real, 3>& origin,
                                                            const std::array<Real, 3>& direction);

/// The curves where the plane n.(x - q) = 0 cuts the 3-D surface s, as polylines: the sign
/// changes of f = n.(S(u, v) - q) on a tessellation grid of s within `tolerance` give the
/// crossing of each grid edge, found on the surface by a 1-D root finder along that edge
/// (every vertex lies on the surface and within 1e-12 of the plane's size of it); segments
/// are chained through the shared edges, and pieces that meet at a seam joined. Between
/// vertices the polyline is within about `tolerance` of the true curve.
/// @throws invalid_input  s.dim() != 3, a zero normal, tolerance <= 0.
template <surface_form Surface, std::floating_point Real>
[[nodiscard]] std::vector<surface_polyline<Real>> intersect_plane(const Surface& s,
                                                                  const std::array<Real, 3>& point,
                                                                  const std::array<Real, 3>& normal,
                                                                  Real tolerance);

/// An intersection curve as a cubic B-spline (3-D, chord-length parameter on [0, 1]) fitted
/// through a finely traced polyline, with the error it reached and the trace itself.
template <std::floating_point Real>
struct surface_intersection_curve {
  bspline<Real> curve;
  Real max_error = 0;            ///< max over the trace's vertices P_i of |P_i - curve(u_i)|
  bool closed = false;           ///< the curve returns to its start: curve(0) == curve(1) exactly
  surface_polyline<Real> trace;  ///< the polyline the curve was fitted through
};

/// The curves where the plane n.(x - q) = 0 cuts the 3-D surface s, as cubic B-splines within
/// `tolerance` (the style of OpenCASCADE's GeomAPI_PointsToBSpline with Tol3D): each polyline
/// of intersect_plane traced at tolerance / 4 (or 1e-3 of the surface's size if coarser),
/// densified along the curve until every chord's sagitta is below tolerance / 8 (each new
/// vertex on the surface and the plane to rounding, as the contour's), then fitted by the
/// automatic-knot tolerance fit (fit_auto.hpp's tolerance_fit, chord-length parameters, at most 1/2
/// the tolerance) and refitted on the same knots with both ends pinned to the trace's ends (so
/// closed curves close exactly); the target halves until the pinned fit is within `tolerance` at
/// every vertex. The fit is an affine combination of the vertices, so the curve stays in the plane
/// to rounding. A trace of 2 or 3 vertices gets degree 1 or 2. max_error is measured at the
/// vertices; between them the trace is dense enough (sagittas below tolerance / 8) that the curve
/// stays within about `tolerance` of the true intersection (tests: densely on a sphere's circles).
/// A loop smaller than the coarse tessellation's cells can be missed, as by intersect_plane.
/// @throws invalid_input  as intersect_plane.
template <surface_form Surface, std::floating_point Real>
[[nodiscard]] std::vector<surface_intersection_curve<Real>> intersect_plane_curves(
    const Surface& s, const std::array<Real, 3>& point, const std::array<Real, 3>& normal,
    Real tolerance);

}  // namespace splinekit

#include <splinekit/detail/surface_geometry.hpp>

namespace splinekit {
template <surface_form Surface, std::floating_point Real>
surface_hit<Real> closest_point(const Surface& s, std::span<const Real> p, int samples) {
  return detail::closest_point_impl(s, p, samples);
}
template <surface_form Surface, std::floating_point Real>
std::vector<surface_hit<Real>> intersect_line(const Surface& s, const std::array<Real, 3>& origin,
                                              const std::array<Real, 3>& direction) {
  return detail::intersect_line_impl(s, origin, direction);
}
template <surface_form Surface, std::floating_point Real>
std::vector<surface_polyline<Real>> intersect_plane(const Surface& s,
                                                    const std::array<Real, 3>& point,
                                                    const std::array<Real, 3>& normal,
                                                    Real tolerance) {
  return detail::intersect_plane_impl(s, point, normal, tolerance);
}
template <surface_form Surface, std::floating_point Real>
std::vector<surface_intersection_curve<Real>> intersect_plane_curves(
    const Surface& s, const std::array<Real, 3>& point, const std::array<Real, 3>& normal,
    Real tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw invalid_input(detail::cat("tolerance = ", tolerance, " must be positive and finite"));
  std::vector<surface_intersection_curve<Real>> out;
  // The contour at a quarter of the tolerance, but no finer than 1e-3 of the surface's size
  // (a finer tessellation grows as 1 / tolerance); the trace is then densified along the
  // curve itself to chords with sagitta below tolerance / 8.
  const auto [size, mag] = detail::surface_size<Surface, Real>(s);
  const Real coarse = std::max(tolerance / 4, Real(1e-3) * size);
  for (auto& pl : detail::densified_plane_trace(s, point, normal, coarse, tolerance / 8))
    out.push_back(detail::fit_intersection_curve(std::move(pl), tolerance));
  return out;
}
}  // namespace splinekit
