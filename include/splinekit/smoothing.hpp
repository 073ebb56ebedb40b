// SPDX-License-Identifier: MIT
#pragma once
// Cubic smoothing splines: the natural cubic minimising sum_i w_i |y_i - s(x_i)|^2 +
// lambda * integral |s''|^2, with lambda given or chosen by generalized cross-validation, in
// O(n) per lambda (Reinsch's banded algorithm), for functions and for curves. The result is a
// bspline<Real> on SciPy's knots, as scipy.interpolate.make_smoothing_spline returns.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/smoothing.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/periodic.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// How smoothing_spline chooses lambda by GCV.
enum class gcv_search {
  /// SciPy 1.10's choice: minimize_scalar(method='bounded') on lambda in (0, n) with
  /// xatol = 1e-5, replayed step for step, so that the same data give SciPy's lambda. Linear
  /// in lambda and bounded by n: data whose natural lambda lies far outside (0, n) (x badly
  /// scaled, tiny or huge weights) get a lambda at the bound, as in SciPy.
  scipy,
  /// Scale-free: a scan of 61 values of log lambda over 1e-12..1e12 times the balance
  /// tr(R) / tr(Q^T W^-1 Q), then the same bounded Brent on log lambda around the best one.
  log_scan
};

/// Options of the GCV search.
struct smoothing_options {
  gcv_search search = gcv_search::scipy;
  /// The bounded Brent's absolute tolerance (on lambda for scipy, on ln lambda for log_scan).
  double xatol = 1e-5;
  /// At most this many GCV evaluations in the Brent phase (SciPy's maxiter).
  int max_evaluations = 500;
};

/// A smoothing spline and the numbers that describe it.
template <std::floating_point Real>
struct smoothing_result {
  /// The natural cubic on knots [x_0 (4 times), x_1, ..., x_{n-2}, x_{n-1} (4 times)] with
  /// n + 2 control points of dim() coordinates (SciPy's BSpline layout).
  bspline<Real> spline;
  Real lambda;          ///< the lambda used (given or chosen)
  Real gcv;             ///< SciPy's GCV at lambda: (sum_i |y_i - s(x_i)|^2 / n) / (1 - tr(A) / n)^2
  Real dof;             ///< tr(A), the influence matrix's trace: effective degrees of freedom
  Real residual;        ///< sum_i w_i |y_i - s(x_i)|^2
  int evaluations = 1;  ///< how many solves the GCV search took (1 for a given lambda)
  /// A bound on the condition number of the pentadiagonal system at lambda (Gershgorin),
  /// about 16 lambda / (w h^3) for spacing h and weight w: s'' carries a relative rounding
  /// error up to ~eps * condition, the values much less (docs/smoothing.md, Robustness).
  Real condition = Real(1);
};

namespace detail {

template <std::floating_point Real>
void require_smoothing_data(std::span<const Real> x, std::span<const Real> y, std::size_t dim,
                            std::span<const Real> weights) {
  require_function_data(x, y, dim, 3, "smoothing spline");
  if (!weights.empty() && weights.size() != x.size())
    throw invalid_input(cat("weights has ", weights.size(), " values; expected ", x.size(),
                            " (one per abscissa) or none"));
  // W^-1 enters the system, so every weight must be positive (SciPy requires the same).
  require_positive(weights, "weights");
}

template <std::floating_point Real>
smoothing_result<Real> smoothing_finish(smoothing_system<Real>& sys, std::span<const Real> x,
                                        std::size_t dim, Real lambda, int evaluations) {
  const auto e = sys.solve(lambda, true);
  std::vector<Real> t;
  t.reserve(x.size() + 6);
  t.insert(t.end(), 3, x.front());
  t.insert(t.end(), x.begin(), x.end());
  t.insert(t.end(), 3, x.back());
  return {bspline<Real>(knot_vector<Real>(std::move(t), 3), sys.bspline_coefficients(), dim),
          lambda,
          e.gcv,
          e.dof,
          e.residual,
          evaluations,
          sys.condition(lambda)};
}

inline void require_gcv_options(const smoothing_options& o) {
  if (!(o.xatol > 0) || !std::isfinite(o.xatol))
    throw invalid_input(cat("xatol = ", o.xatol, " must be finite and positive"));
  if (o.max_evaluations < 1)
    throw invalid_input(cat("max_evaluations = ", o.max_evaluations, " must be >= 1"));
}

template <std::floating_point Real>
void require_periodic_smoothing_data(std::span<const Real> x, std::span<const Real> y,
                                     std::size_t dim, Real period, std::span<const Real> weights) {
  require_smoothing_data(x, y, dim, weights);
  const Real span = x.back() - x.front();
  if (!is_finite(period) || !(period > span) || !(x.back() < x.front() + period))
    throw invalid_input(cat("period = ", period, " must be finite and exceed x[", x.size() - 1,
                            "] - x[0] = ", span,
                            " (the sites of one period, x_0 + period not repeated)"));
}

/// The parameters of a closed curve's points in [0, 1) (the closing chord included; the
/// last, 1, belongs to P_0 again and is left out).
template <std::floating_point Real>
[[nodiscard]] std::vector<Real> closed_curve_sites(std::span<const Real> points, std::size_t dim,
                                                   parameterization kind) {
  const auto closed = closed_polygon(points, dim, 3);
  auto u = curve_parameters(std::span<const Real>(closed), dim, kind);
  u.pop_back();
  return u;
}

template <std::floating_point Real>
smoothing_result<Real> periodic_smoothing_finish(periodic_smoothing_system<Real>& sys,
                                                 std::span<const Real> x, Real period,
                                                 std::size_t dim, Real lambda, int evaluations) {
  const auto e = sys.solve(lambda, true);
  std::vector<Real> xs(x.begin(), x.end());
  xs.push_back(x.front() + period);
  const auto g = sys.values();
  std::vector<Real> gs(g.begin(), g.end());
  gs.insert(gs.end(), g.begin(), g.begin() + static_cast<std::ptrdiff_t>(dim));
  return {
      interpolate_periodic_checked(std::span<const Real>(xs), std::span<const Real>(gs), dim, 3),
      lambda,
      e.gcv,
      e.dof,
      e.residual,
      evaluations,
      sys.condition(lambda)};
}

/// The GCV search of smoothing_spline_gcv on a system (smoothing_system or
/// periodic_smoothing_system: size(), condition(), balance(), solve()); returns lambda and
/// counts the solves in `evaluations`.
template <class System, class Real = typename System::real_type>
[[nodiscard]] Real gcv_lambda(System& sys, const smoothing_options& o, int& evaluations) {
  Real lambda(0);
  const Real xatol = static_cast<Real>(o.xatol);
  // A trial lambda whose system is too ill-conditioned for Real (condition() beyond 1 / eps,
  // where the solution carries no correct digit of s'', or an LDL^T pivot lost to rounding)
  // scores worse than any usable one, and worse the larger lambda is (the condition grows
  // with lambda), so that the search moves towards smaller lambda.
  const Real hi = static_cast<Real>(sys.size());
  const Real unusable = Real(1) / std::numeric_limits<Real>::epsilon();
  auto gcv_at = [&](Real lam) {
    const Real big = std::numeric_limits<Real>::max() / Real(4);
    if (!(sys.condition(lam) <= unusable)) return big + big * (lam / (lam + hi));
    try {
      // a trace outside [0, n] has lost its digits to rounding (lambda tr(M^-1 P) cancels
      // against n at large lambda): unusable as well
      const auto e = sys.solve(lam, true);
      if (!(e.dof >= Real(0) && e.dof <= hi)) return big + big * (lam / (lam + hi));
      return e.gcv;
    } catch (const numerical_error&) {
      return big + big * (lam / (lam + hi));
    }
  };
  if (o.search == gcv_search::scipy) {
    auto f = [&](Real lam) { return gcv_at(lam); };
    lambda =
        scipy_bounded_minimum<Real>(f, Real(0), hi, xatol, o.max_evaluations, evaluations).first;
  } else {
    const Real centre = std::log(sys.balance());
    const Real half = Real(12) * std::log(Real(10));
    constexpr int grid = 61;
    auto f = [&](Real rho) { return gcv_at(std::exp(rho)); };
    int best = 0;
    Real fbest = std::numeric_limits<Real>::infinity();
    for (int k = 0; k < grid; ++k) {
      const Real rho = centre - half + Real(2) * half * Real(k) / Real(grid - 1);
      const Real v = f(rho);
      if (v < fbest) {  // NaN-free: a ratio of positive sums, or the breakdown score
        fbest = v;
        best = k;
      }
    }
    const Real step = Real(2) * half / Real(grid - 1);
    const Real rho0 = centre - half + step * Real(best);
    int brent = 0;
    const auto m =
        scipy_bounded_minimum<Real>(f, rho0 - step, rho0 + step, xatol, o.max_evaluations, brent);
    lambda = m.second <= fbest ? std::exp(m.first) : std::exp(rho0);
    evaluations = grid + brent;
  }
  return lambda;
}

}  // namespace detail

/// The cubic smoothing spline of function data with a given lambda: the natural cubic s
/// minimising sum_i w_i |y_i - s(x_i)|^2 + lambda * integral_{x_0}^{x_{n-1}} |s''(u)|^2 du,
/// with SciPy's convention (weights not squared; lambda as in make_smoothing_spline, so the
/// same lambda gives the same spline). Several columns (dim > 1) share lambda; a curve
/// through points with given parameters is this with x = the parameters.
///
/// lambda = 0 gives the natural interpolating cubic, lambda -> infinity the weighted
/// least-squares line. O(n) time and memory: Reinsch's pentadiagonal system, LDL^T.
/// @param x        finite, strictly increasing, at least 3 values
/// @param y        dim values per abscissa (point-major), finite
/// @param lambda   finite, >= 0
/// @param weights  empty (all 1) or one finite w_i > 0 per abscissa
/// @throws invalid_input    any rule above broken (the message names the value and index)
/// @throws numerical_error  the system breaks down in rounding (a pivot is given)
///
///     std::vector<double> x{0, 1, 2, 3, 4}, y{0, 1.2, 1.9, 3.2, 3.9};
///     auto r = splinekit::smoothing_spline(x, y, 1, 0.5);  // r.spline, r.gcv, r.dof
///
/// Reference: C. H. Reinsch, "Smoothing by spline functions", Numer. Math. 10 (1967);
/// Green & Silverman, "Nonparametric Regression and GLMs", ch. 2.
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> lambda, std::span<const std::type_identity_t<Real>> weights = {}) {
  detail::require_smoothing_data(x, y, dim, weights);
  if (!(lambda >= Real(0)) || !detail::is_finite(lambda))
    throw invalid_input(detail::cat("lambda = ", lambda, " must be finite and >= 0"));
  detail::smoothing_system<Real> sys(x, y, dim, weights);
  return detail::smoothing_finish(sys, x, dim, lambda, 1);
}

/// The cubic smoothing spline with lambda chosen by generalized cross-validation: lambda
/// minimises GCV(lambda) = (sum_i |y_i - s(x_i)|^2 / n) / (1 - tr(A(lambda)) / n)^2, A the
/// influence matrix (its trace from the band of the inverse, Hutchinson & de Hoog), exactly
/// SciPy 1.10's criterion (its numerator is unweighted even with weights; several columns
/// sum their residuals). By default the search is SciPy's (gcv_search::scipy), so the same
/// data give SciPy's lambda; gcv_search::log_scan is scale-free. O(n) per evaluation, about
/// 20-40 evaluations.
/// A trial lambda whose system is too ill-conditioned for Real (the result's `condition`
/// bound beyond 1 / eps: lambda so large against the spacing of x, ~16 lambda / (w h^3),
/// that s'' would carry no correct digit) scores worse than any usable one, so the search
/// returns the best usable lambda; SciPy evaluates those too and may return one of them.
/// @throws invalid_input    as smoothing_spline; o.xatol not positive or o.max_evaluations < 1
/// @throws numerical_error  the system breaks down at the chosen lambda (every trial did)
///
/// Reference: Wahba, "Spline Models for Observational Data" (1990), ch. 4; Hutchinson & de
/// Hoog, "Smoothing noisy data with spline functions", Numer. Math. 47 (1985).
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline_gcv(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_options o = {}) {
  detail::require_smoothing_data(x, y, dim, weights);
  detail::require_gcv_options(o);
  detail::smoothing_system<Real> sys(x, y, dim, weights);
  int evaluations = 0;
  const Real lambda = detail::gcv_lambda(sys, o, evaluations);
  return detail::smoothing_finish(sys, x, dim, lambda, evaluations + 1);
}

/// A smoothing curve through points (flat, dim values each): parameters by `kind` in
/// [0, 1] (docs/vocabulary.md), then smoothing_spline with one lambda for every coordinate.
/// Consecutive points must differ (chord and centripetal parameters must increase).
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_curve(
    std::span<const Real> points, std::size_t dim, std::type_identity_t<Real> lambda,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  const auto u = curve_parameters(points, dim, kind);
  return smoothing_spline(std::span<const Real>(u), points, dim, lambda, weights);
}

/// smoothing_curve with lambda by GCV on the residuals summed over the coordinates.
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_curve_gcv(
    std::span<const Real> points, std::size_t dim,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_options o = {}) {
  const auto u = curve_parameters(points, dim, kind);
  return smoothing_spline_gcv(std::span<const Real>(u), points, dim, weights, o);
}

/// The periodic cubic smoothing spline (issue 15): the C2 cubic s of period T that minimises
/// sum_i w_i |y_i - s(x_i)|^2 + lambda * integral over one period of |s''|^2, with knots at
/// the sites. x_0 < ... < x_{m-1} < x_0 + T are the sites of one period, each observed once
/// (do not repeat x_0 + T). lambda = 0 interpolates (the periodic cubic through the data),
/// lambda -> infinity gives the weighted mean (the constant; a periodic function has no
/// line). The system is Reinsch's with cyclic bands, (R + lambda Q^T W^-1 Q) gamma = Q^T y,
/// solved in O(m) as its band part plus a rank-4 correction of the corners (Woodbury), the
/// GCV trace from the band of the inverse and the same correction
/// (detail::periodic_smoothing_system). The spline is interpolate_periodic(x..., x_0 + T) of
/// the smoothed values: a periodic B-spline on [x_0, x_0 + T]; evaluate it with
/// boundary::periodic anywhere.
/// @param x        finite, strictly increasing, at least 3 sites, x_{m-1} < x_0 + period
/// @param period   finite, > x_{m-1} - x_0
/// @param lambda   finite, >= 0
/// @param weights  empty (all 1) or one finite w_i > 0 per site
/// @throws invalid_input    any rule above broken (the message names the value)
/// @throws numerical_error  the system breaks down in rounding
///
///     std::vector<double> x{0, 1, 2, 3, 4, 5}, y{0, 0.9, 0.8, 0.1, -0.9, -0.8};
///     auto r = splinekit::smoothing_spline_periodic(x, y, 1, 0.1, 6.0);
///     double v = r.spline.value(7.0, 0, splinekit::boundary::periodic);  // = s(1)
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline_periodic(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> lambda, std::type_identity_t<Real> period,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  detail::require_periodic_smoothing_data(x, y, dim, period, weights);
  if (!(lambda >= Real(0)) || !detail::is_finite(lambda))
    throw invalid_input(detail::cat("lambda = ", lambda, " must be finite and >= 0"));
  detail::periodic_smoothing_system<Real> sys(x, period, y, dim, weights);
  return detail::periodic_smoothing_finish(sys, x, period, dim, lambda, 1);
}

/// smoothing_spline_periodic with lambda by GCV (the criterion and the searches of
/// smoothing_spline_gcv; n = m sites).
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline_periodic_gcv(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> period, std::span<const std::type_identity_t<Real>> weights = {},
    smoothing_options o = {}) {
  detail::require_periodic_smoothing_data(x, y, dim, period, weights);
  detail::require_gcv_options(o);
  detail::periodic_smoothing_system<Real> sys(x, period, y, dim, weights);
  int evaluations = 0;
  const Real lambda = detail::gcv_lambda(sys, o, evaluations);
  return detail::periodic_smoothing_finish(sys, x, period, dim, lambda, evaluations + 1);
}

/// A closed smoothing curve through points P_0..P_{m-1} (flat, dim values each; P_0 is not
/// repeated): parameters by `kind` over the closed polygon (the closing chord included) in
/// [0, 1], then smoothing_spline_periodic with period 1.
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_closed_curve(
    std::span<const Real> points, std::size_t dim, std::type_identity_t<Real> lambda,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  const auto u = detail::closed_curve_sites(points, dim, kind);
  return smoothing_spline_periodic(std::span<const Real>(u), points, dim, lambda, Real(1), weights);
}

/// smoothing_closed_curve with lambda by GCV on the residuals summed over the coordinates.
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_closed_curve_gcv(
    std::span<const Real> points, std::size_t dim,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_options o = {}) {
  const auto u = detail::closed_curve_sites(points, dim, kind);
  return smoothing_spline_periodic_gcv(std::span<const Real>(u), points, dim, Real(1), weights, o);
}

/// The same functions deduce Real from a std::vector (docs/vocabulary.md).
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline(
    const std::vector<Real>& x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> lambda, std::span<const std::type_identity_t<Real>> weights = {}) {
  return smoothing_spline(std::span<const Real>(x), y, dim, lambda, weights);
}
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline_gcv(
    const std::vector<Real>& x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_options o = {}) {
  return smoothing_spline_gcv(std::span<const Real>(x), y, dim, weights, o);
}
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_curve(
    const std::vector<Real>& points, std::size_t dim, std::type_identity_t<Real> lambda,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  return smoothing_curve(std::span<const Real>(points), dim, lambda, kind, weights);
}
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_curve_gcv(
    const std::vector<Real>& points, std::size_t dim,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_options o = {}) {
  return smoothing_curve_gcv(std::span<const Real>(points), dim, kind, weights, o);
}

template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline_periodic(
    const std::vector<Real>& x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> lambda, std::type_identity_t<Real> period,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  return smoothing_spline_periodic(std::span<const Real>(x), y, dim, lambda, period, weights);
}
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_spline_periodic_gcv(
    const std::vector<Real>& x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::type_identity_t<Real> period, std::span<const std::type_identity_t<Real>> weights = {},
    smoothing_options o = {}) {
  return smoothing_spline_periodic_gcv(std::span<const Real>(x), y, dim, period, weights, o);
}
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_closed_curve(
    const std::vector<Real>& points, std::size_t dim, std::type_identity_t<Real> lambda,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  return smoothing_closed_curve(std::span<const Real>(points), dim, lambda, kind, weights);
}
template <std::floating_point Real>
[[nodiscard]] smoothing_result<Real> smoothing_closed_curve_gcv(
    const std::vector<Real>& points, std::size_t dim,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}, smoothing_options o = {}) {
  return smoothing_closed_curve_gcv(std::span<const Real>(points), dim, kind, weights, o);
}

}  // namespace splinekit
