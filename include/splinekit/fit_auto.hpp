// SPDX-License-Identifier: MIT
#pragma once
// Fitting with knots chosen automatically: Dierckx's smoothing fit to a residual target s (as
// FITPACK's curfit/parcur behind SciPy's splrep/splprep), the CAD-style fit within a maximum
// distance (as OpenCASCADE's GeomAPI_PointsToBSpline with Tol3D), global knot removal of a
// curve to a tolerance (data reduction), and least squares with pinned ends. docs/fitting_auto.md.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/fit_auto.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/fit.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/parameterization.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// How a smoothing fit ended (FITPACK's ier in brackets).
enum class smoothing_status {
  converged,         ///< |residual - s| <= 0.001 s on the chosen knots (ier 0)
  interpolating,     ///< s is below what the interpolating spline leaves; it is returned (-1)
  polynomial,        ///< s >= the least-squares polynomial's residual; it is returned (-2)
  knot_budget,       ///< max_knots ran out with residual > s: NOT within the target (1)
  iteration_failed,  ///< the iteration on p left its bracket: NOT within 0.001 s (2)
  iteration_limit    ///< max_iterations reached: NOT within 0.001 s (3)
};

/// Options of the smoothing fit; the defaults are FITPACK's as SciPy calls it.
struct smoothing_fit_options {
  std::size_t max_knots = 0;  ///< knot budget n_max (0: m + k + 1, the interpolating spline's)
  double tolerance = 0.001;   ///< relative tolerance on residual = s
  int max_iterations = 20;    ///< iterations on the smoothing parameter p
};

/// The result of a smoothing fit: the spline, the residual it reached and how it ended.
template <std::floating_point Real>
struct smoothing_fit_result {
  bspline<Real> spline;
  Real residual;   ///< sum_i (w_i |y_i - s(u_i)|)^2 of `spline` (FITPACK's fp)
  Real smoothing;  ///< the target s
  Real p;  ///< Dierckx's smoothing parameter (< 0: a least-squares spline, no smoothing term)
  smoothing_status status;
  std::vector<Real> u;  ///< the parameters of the data (x for functions)
  /// true unless the status says the target was missed (knot_budget, iteration_*).
  [[nodiscard]] bool reached() const noexcept {
    return status == smoothing_status::converged || status == smoothing_status::interpolating ||
           status == smoothing_status::polynomial;
  }
};

/// Dierckx's smoothing spline of degree k through data (x_i, y_i) (dim values each): the
/// spline with the fewest knots FITPACK's strategy finds such that the weighted residual
/// sum_i (w_i |y_i - s(x_i)|)^2 <= s, then made as smooth as the residual = s allows (the
/// jumps of the k-th derivative at the knots are minimised with the residual as constraint).
///
/// Knots: none at first (the least-squares polynomial); while the residual exceeds s, new
/// knots go at the middle datum of the knot intervals with the largest residual (one, then
/// as many as the last step's gain predicts); then the smoothing parameter p is found by
/// rational interpolation with residual(p) = s within 0.001 s. The same knots and
/// coefficients as SciPy's splrep(x, y, w, k=k, s=s) (tests/reference: 1e-10 relative).
/// O(m k^2) per knot set and per iteration; m data.
/// @param x  strictly increasing, finite, more than k values
/// @param y  dim values per abscissa, finite
/// @param s  the residual target, finite, >= 0 (0: interpolation)
/// @param degree  1..5
/// @param weights  empty (all 1) or one finite w_i > 0 per abscissa (they multiply residuals)
/// @throws invalid_input  any rule above broken (the message names the value and index)
/// Check reached(): a status of knot_budget or iteration_* means the target was missed;
/// `residual` says what was reached.
///
///     std::vector<double> x{0, 1, 2, 3, 4, 5, 6, 7}, y{0, 1, 0, 2, 1, 3, 2, 4};
///     auto r = splinekit::smoothing_fit(x, y, 1, 0.5);  // r.residual ~ 0.5
///
/// Reference: P. Dierckx, "Curve and Surface Fitting with Splines", Oxford 1993, ch. 5;
/// FITPACK curfit / parcur; SciPy scipy.interpolate.splrep.
template <std::floating_point Real>
[[nodiscard]] smoothing_fit_result<Real> smoothing_fit(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> s, int degree = 3,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_fit_options o = {}) {
  detail::require_dim(dim, "y");
  detail::require_increasing(x, "x");
  if (degree < 1 || degree > 5)
    throw invalid_input(detail::cat("degree = ", degree, " must be in 1..5"));
  const auto k = static_cast<std::size_t>(degree);
  const std::size_t m = x.size();
  if (m <= k)
    throw invalid_input(
        detail::cat("degree ", degree, " needs at least ", k + 1, " data points, got ", m));
  if (y.size() != m * dim)
    throw invalid_input(detail::cat("y has ", y.size(), " values; ", m, " abscissas in dim ", dim,
                                    " need ", m * dim));
  detail::require_finite_points(y, dim, "y");
  if (!(s >= Real(0)) || !detail::is_finite(s))
    throw invalid_input(detail::cat("s = ", s, " must be finite and >= 0"));
  std::vector<Real> w(weights.begin(), weights.end());
  if (w.empty()) w.assign(m, Real(1));
  if (w.size() != m)
    throw invalid_input(detail::cat("weights has ", w.size(), " values; expected ", m));
  detail::require_positive(std::span<const Real>(w), "weights");
  const std::size_t nmax = m + k + 1;
  const std::size_t nest = o.max_knots == 0 ? std::max(nmax, 2 * k + 3) : o.max_knots;
  if (nest < 2 * k + 2)
    throw invalid_input(detail::cat("max_knots = ", o.max_knots, " must be at least ", 2 * k + 2,
                                    " for degree ", degree));
  if (!(o.tolerance > 0) || o.max_iterations < 1)
    throw invalid_input(detail::cat("tolerance = ", o.tolerance, " and max_iterations = ",
                                    o.max_iterations, " must be positive"));
  auto st = detail::curfit<Real>(x, y, dim, std::span<const Real>(w), x.front(), x.back(), k, s,
                                 nest, static_cast<Real>(o.tolerance), o.max_iterations);
  const smoothing_status status[] = {
      smoothing_status::polynomial,       smoothing_status::interpolating,
      smoothing_status::converged,        smoothing_status::knot_budget,
      smoothing_status::iteration_failed, smoothing_status::iteration_limit};
  bspline<Real> spl(knot_vector<Real>(std::move(st.t), degree), std::move(st.c), dim);
  return {
      std::move(spl), st.fp, s, st.p, status[st.ier + 2], std::vector<Real>(x.begin(), x.end())};
}

/// The smoothing fit of a parametric curve through points (dim values each), as SciPy's
/// splprep: parameters by `kind` in [0, 1] (chord length is splprep's), then smoothing_fit.
template <std::floating_point Real>
[[nodiscard]] smoothing_fit_result<Real> smoothing_fit_curve(
    std::span<const Real> points, std::size_t dim, std::type_identity_t<Real> s, int degree = 3,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_fit_options o = {}) {
  const auto u = curve_parameters(points, dim, kind);
  return smoothing_fit<Real>(std::span<const Real>(u), points, dim, s, degree, weights, o);
}

/// Options of the tolerance fit.
struct tolerance_fit_options {
  std::size_t max_control_points = 0;  ///< budget (0: one per datum, i.e. interpolation)
  bool throw_on_miss = true;  ///< throw when the budget cannot reach T (else a flagged result)
};

/// The result of a tolerance fit.
template <std::floating_point Real>
struct tolerance_fit_result {
  bspline<Real> spline;
  Real max_error;       ///< max_i |P_i - C(u_i)|, the largest distance reached
  std::size_t worst;    ///< the datum where it is reached
  Real tolerance;       ///< the target T
  bool reached;         ///< max_error <= tolerance
  std::vector<Real> u;  ///< the data's parameters
  [[nodiscard]] std::size_t control_points() const noexcept {
    return spline.control_points().size() / spline.dim();
  }
};

/// A least-squares B-spline of degree p within distance T of every datum: max_i
/// |P_i - C(u_i)| <= T (distances at the data's parameters, which bound the distances of the
/// points to the curve), with as few control points as the search finds.
///
/// Search: from the Bézier fit (p + 1 control points), every knot span holding a datum with
/// an error above T is split between its two middle data, and the fit repeated, until all
/// errors are within T; then each added knot is removed again where the fit stays within T.
/// Each fit is fit() (banded least squares, O(m p^2)); typically O(log) rounds.
/// @param u  the data's parameters (x for functions): strictly increasing, > p values
/// @param T  positive, and at least 64 eps times the data's magnitude
/// @throws invalid_input  bad data, degree < 1, T unreachable in this precision
/// @throws numerical_error  when the budget (options) cannot reach T and throw_on_miss:
///         the message gives the error reached with how many control points.
///
/// Reference: OpenCASCADE GeomAPI_PointsToBSpline (Tol3D); Piegl & Tiller, "The NURBS Book",
/// sec. 9.4.1 (the least-squares fit) and 9.5 (approximation to a tolerance).
template <std::floating_point Real>
[[nodiscard]] tolerance_fit_result<Real> tolerance_fit(
    std::span<const Real> u, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> T, int degree = 3, tolerance_fit_options o = {}) {
  detail::require_dim(dim, "y");
  detail::require_increasing(u, "x");
  if (degree < 1) throw invalid_input(detail::cat("degree = ", degree, " must be >= 1"));
  const std::size_t m = u.size(), p = static_cast<std::size_t>(degree);
  if (m <= p)
    throw invalid_input(
        detail::cat("degree ", degree, " needs at least ", p + 1, " data points, got ", m));
  if (y.size() != m * dim)
    throw invalid_input(detail::cat("y has ", y.size(), " values; ", m, " abscissas in dim ", dim,
                                    " need ", m * dim));
  detail::require_finite_points(y, dim, "y");
  Real scale = 0;
  for (const Real v : y) scale = std::max(scale, std::abs(v));
  detail::require_reachable_tolerance(T, scale, "tolerance");
  const std::size_t budget = o.max_control_points == 0 ? m : o.max_control_points;
  if (budget < p + 1)
    throw invalid_input(detail::cat("max_control_points = ", budget, " must be at least ", p + 1,
                                    " for degree ", degree));
  auto [f, ok] = detail::tolerance_search<Real>(u, y, dim, T, degree, budget);
  if (!ok && o.throw_on_miss)
    throw numerical_error(detail::cat(
        "the tolerance fit reached a max error of ", f.max_error, " (at point ", f.worst, ") with ",
        f.spline.control_points().size() / dim, " control points, above tolerance = ", T,
        " (budget ", budget, " control points)"));
  return {std::move(f.spline), f.max_error, f.worst, T, ok, std::vector<Real>(u.begin(), u.end())};
}

/// The tolerance fit of a parametric curve: parameters by `kind` in [0, 1], then tolerance_fit.
template <std::floating_point Real>
[[nodiscard]] tolerance_fit_result<Real> tolerance_fit_curve(
    std::span<const Real> points, std::size_t dim, std::type_identity_t<Real> T, int degree = 3,
    parameterization kind = parameterization::chord_length, tolerance_fit_options o = {}) {
  const auto u = curve_parameters(points, dim, kind);
  return tolerance_fit<Real>(std::span<const Real>(u), points, dim, T, degree, o);
}

/// The result of reduce_knots: the curve, a bound on how far it moved, the removals.
template <std::floating_point Real>
struct reduction_result {
  bspline<Real> curve;
  Real max_error;       ///< bound on max_u |original(u) - curve(u)| (<= the tolerance)
  std::size_t removed;  ///< knots removed (counting multiplicity)
};

/// Global knot removal (data reduction): removes interior knots of `c`, one copy at a time
/// with Tiller's algorithm (The NURBS Book A5.8), greedily in passes over all knots, keeping a
/// removal only when the result stays within `tolerance` of the ORIGINAL curve everywhere.
/// The bound: the reduced curve is refined back to the original knots (exact knot insertion)
/// and compared control point by control point; since both are then combinations of the same
/// non-negative basis functions summing to one, max_u |c(u) - r(u)| <= max_i |P_i - Q_i|.
/// O(K n p) per pass for K interior knots and n control points.
/// @throws invalid_input  tolerance not positive or below what the precision can reach for
///         the control points' magnitude.
///
/// Reference: Tiller, "Knot-removal algorithms for NURBS curves and surfaces", CAD 24 (1992);
/// Piegl & Tiller, "The NURBS Book", sec. 5.4 and 9.5.
template <std::floating_point Real>
[[nodiscard]] reduction_result<Real> reduce_knots(const bspline<Real>& c,
                                                  std::type_identity_t<Real> tolerance) {
  Real scale = 0;
  for (const Real v : c.control_points()) scale = std::max(scale, std::abs(v));
  detail::require_reachable_tolerance(tolerance, scale, "tolerance");
  auto [r, removed] = detail::greedy_knot_removal(c, tolerance);
  const Real bound = detail::removal_bound(c, r);
  return {std::move(r), bound, removed};
}

/// Pinned ends for fit_pinned: start[j] (dim values) is the j-th derivative at the domain's
/// start (j = 0: the point, 1: the first derivative, ...), end[j] the same at its end.
template <std::floating_point Real>
struct end_constraints {
  std::vector<std::vector<Real>> start, end;
};

/// The least-squares B-spline on clamped `knots` that minimises sum_i (w_i |y_i - s(x_i)|)^2
/// subject to s^(j)(a) = start[j] and s^(j)(b) = end[j] exactly (to rounding): the pinned
/// control points are solved first (on clamped knots each end derivative is triangular in the
/// end control points), the others by banded least squares on the reduced data.
/// O(m p^2 + n p^2).
/// @throws invalid_input  unclamped knots, more constraints at an end than degree + 1, more in
///         all than control points, a constraint of the wrong size or not finite, and fit()'s
///         data rules.
/// @throws numerical_error  the free control points are not determined by the data (fewer
///         data than free control points, or spans without data: the Cholesky pivot).
///
/// Reference: Piegl & Tiller, "The NURBS Book", sec. 9.4.2 (constrained least squares).
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_pinned(std::span<const Real> x,
                                       std::span<const std::type_identity_t<Real>> y,
                                       std::size_t dim,
                                       knot_vector<std::type_identity_t<Real>> knots,
                                       const end_constraints<std::type_identity_t<Real>>& ends,
                                       std::span<const std::type_identity_t<Real>> weights = {}) {
  detail::require_weighted_data(x, y, dim, weights);
  if (knots.degree() < 1)
    throw invalid_input(detail::cat("degree = ", knots.degree(), " must be >= 1"));
  const auto dom = knots.domain();
  if (x.empty() || !(dom.lo <= x.front() && x.back() <= dom.hi))
    throw invalid_input(x.empty() ? std::string("x is empty")
                                  : detail::cat("x spans [", x.front(), ", ", x.back(),
                                                "], outside the knots' domain [", dom.lo, ", ",
                                                dom.hi, "]"));
  const auto p = static_cast<std::size_t>(knots.degree());
  const auto tv = knots.values();
  const std::size_t n = knots.count();
  if (!(tv[0] == tv[p]) || !(tv[tv.size() - 1] == tv[tv.size() - 1 - p]))
    throw invalid_input("fit_pinned needs clamped knots (the first and last degree + 1 equal)");
  auto check = [&](const std::vector<std::vector<Real>>& v, const char* name) {
    if (v.size() > p + 1)
      throw invalid_input(detail::cat(name, " has ", v.size(), " constraints; degree ", p,
                                      " allows at most ", p + 1, " (orders 0..", p, ")"));
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (v[j].size() != dim)
        throw invalid_input(
            detail::cat(name, "[", j, "] has ", v[j].size(), " values; expected ", dim));
      for (std::size_t c = 0; c < dim; ++c)
        if (!detail::is_finite(v[j][c]))
          throw invalid_input(
              detail::cat(name, "[", j, "][", c, "] = ", v[j][c], " is not finite"));
    }
  };
  check(ends.start, "start");
  check(ends.end, "end");
  if (ends.start.size() + ends.end.size() > n)
    throw invalid_input(detail::cat(ends.start.size() + ends.end.size(),
                                    " end constraints exceed the ", n, " control points"));
  return detail::pinned_least_squares<Real>(x, y, dim, std::move(knots), ends.start, ends.end,
                                            weights);
}

/// Deduction from std::vector (docs/vocabulary.md).
template <std::floating_point Real>
[[nodiscard]] smoothing_fit_result<Real> smoothing_fit(
    const std::vector<Real>& x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> s, int degree = 3,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_fit_options o = {}) {
  return smoothing_fit(std::span<const Real>(x), y, dim, s, degree, weights, o);
}
template <std::floating_point Real>
[[nodiscard]] tolerance_fit_result<Real> tolerance_fit(
    const std::vector<Real>& u, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> T, int degree = 3, tolerance_fit_options o = {}) {
  return tolerance_fit(std::span<const Real>(u), y, dim, T, degree, o);
}

template <std::floating_point Real>
[[nodiscard]] smoothing_fit_result<Real> smoothing_fit_curve(
    const std::vector<Real>& points, std::size_t dim, std::type_identity_t<Real> s, int degree = 3,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_fit_options o = {}) {
  return smoothing_fit_curve(std::span<const Real>(points), dim, s, degree, kind, weights, o);
}
template <std::floating_point Real>
[[nodiscard]] tolerance_fit_result<Real> tolerance_fit_curve(
    const std::vector<Real>& points, std::size_t dim, std::type_identity_t<Real> T, int degree = 3,
    parameterization kind = parameterization::chord_length, tolerance_fit_options o = {}) {
  return tolerance_fit_curve(std::span<const Real>(points), dim, T, degree, kind, o);
}

template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_pinned(const std::vector<Real>& x,
                                       std::span<const std::type_identity_t<Real>> y,
                                       std::size_t dim,
                                       knot_vector<std::type_identity_t<Real>> knots,
                                       const end_constraints<std::type_identity_t<Real>>& ends,
                                       std::span<const std::type_identity_t<Real>> weights = {}) {
  return fit_pinned(std::span<const Real>(x), y, dim, std::move(knots), ends, weights);
}

}  // namespace splinekit
