// SPDX-License-Identifier: MIT
#pragma once
// Calculus on every form: definite integrals (a vector for curves), antiderivatives as a form
// of the same kind, the real roots of s(u) = y with the flat pieces at level y as intervals,
// and the local extrema. Exact for splinekit::rational where the operation is rational
// (integrals and antiderivatives of the polynomial forms).

#include <concepts>
#include <cstddef>
#include <optional>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/calculus.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

namespace detail {
template <class S>
struct calculus_traits : std::false_type {};
template <scalar R>
struct calculus_traits<bspline<R>> : std::true_type {
  using real = R;
  static constexpr bool rational = false;
};
template <scalar R>
struct calculus_traits<bezier<R>> : calculus_traits<bspline<R>> {};
template <scalar R>
struct calculus_traits<ppoly<R>> : calculus_traits<bspline<R>> {};
template <scalar R>
struct calculus_traits<hermite_spline<R>> : calculus_traits<bspline<R>> {};
template <std::floating_point R>
struct calculus_traits<uniform_cubic_spline<R>> : calculus_traits<bspline<R>> {};
template <scalar R>
struct calculus_traits<nurbs<R>> : std::true_type {
  using real = R;
  static constexpr bool rational = true;
};
}  // namespace detail

/// Any of the six forms (the families return these).
template <class S>
concept calculus_form = detail::calculus_traits<std::remove_cvref_t<S>>::value;
/// The five polynomial forms (all but nurbs): integrals and antiderivatives in closed form.
template <class S>
concept polynomial_form =
    calculus_form<S> && !detail::calculus_traits<std::remove_cvref_t<S>>::rational;
/// The scalar type of a form.
template <calculus_form S>
using calculus_real_t = typename detail::calculus_traits<std::remove_cvref_t<S>>::real;

// ---------------------------------------------------------------------------------------------
// Integrals

/// The definite integral of s from a to b: dim() values (one per coordinate).
///
/// a > b gives the negative; a == b gives zeros. The polynomial pieces are cut at a and b and
/// each contributes (length) x (mean of its Bézier control points), so the result is exact for
/// exact Real (splinekit::rational), and in floating point a sum of well-conditioned terms.
/// Outside the domain the boundary policy of evaluation applies: boundary::error (default)
/// throws, clamp integrates the end value as a constant (as s(u, clamp) evaluates),
/// extrapolate continues the end pieces (as s(u, extrapolate)), periodic repeats the domain's
/// pieces with its period (over several periods: O(periods pieces degree dim), exact for exact
/// Real; at most 10^7 pieces). O(pieces degree dim).
/// @throws out_of_domain  a or b not finite, or outside the domain with boundary::error
///
///     splinekit::ppoly<double> q({0, 1}, {0, 0, 1}, 3, 1);  // u^2 on [0, 1]
///     auto area = splinekit::integral(q, 0.0, 1.0);         // {1/3}
template <polynomial_form S>
[[nodiscard]] std::vector<calculus_real_t<S>> integral(const S& s, calculus_real_t<S> a,
                                                       calculus_real_t<S> b,
                                                       boundary bd = boundary::error) {
  using Real = calculus_real_t<S>;
  auto v = detail::polynomial_integral(detail::form_pieces_on(s, a, b, bd, "integral"), s.dim());
  if (b < a)
    for (Real& x : v) x = -x;
  return v;
}

/// The integral over the whole domain.
template <polynomial_form S>
[[nodiscard]] std::vector<calculus_real_t<S>> integral(const S& s) {
  const auto d = s.domain();
  return integral(s, d.lo, d.hi);
}

/// Result of integral_estimate: the value, an error estimate, the quadrature intervals used.
template <std::floating_point Real>
struct integral_result {
  std::vector<Real> value;  ///< dim() values
  Real error;               ///< estimate of sum_c |error_c| (0 for polynomial forms: exact rule)
  std::size_t intervals;    ///< quadrature intervals (the pieces for polynomial forms)
};

/// The integral of a NURBS curve's coordinates from a to b, with an error estimate.
///
/// A rational function has no antiderivative of the same kind (logarithms, arctangents), so
/// each rational Bézier piece is integrated by adaptive Gauss–Kronrod G7/K15 (QUADPACK's qk15),
/// bisecting the interval with the largest |K15 - G7| until the estimates (summed over the
/// coordinates and intervals) are <= tolerance, plus a rounding term. The estimate |K15 - G7|
/// overestimates the error of a smooth integrand by orders of magnitude; it is not a rigorous
/// bound. tolerance < 0 (the default): 1e3 eps sum_pieces (length x max |P|), about 2e-13
/// of the integral's scale in double. Boundary rules as integral() (extrapolate: a weight that
/// reaches 0 is a pole: numerical_error).
/// @throws out_of_domain    as integral()
/// @throws numerical_error  the tolerance cannot be met within 20000 intervals
template <std::floating_point Real>
[[nodiscard]] integral_result<Real> integral_estimate(const nurbs<Real>& s, Real a, Real b,
                                                      Real tolerance = Real(-1),
                                                      boundary bd = boundary::error) {
  if (!(tolerance == tolerance))
    throw invalid_input(detail::cat("integral: tolerance = ", tolerance, " is not a number"));
  auto r = detail::rational_integral(detail::form_pieces_on(s, a, b, bd, "integral"), s.dim(),
                                     tolerance);
  if (b < a)
    for (Real& x : r.value) x = -x;
  return {std::move(r.value), r.error, r.intervals};
}

/// The same for the polynomial forms: the exact rule, error 0 (rounding aside).
template <polynomial_form S>
requires std::floating_point<calculus_real_t<S>>
[[nodiscard]] integral_result<calculus_real_t<S>> integral_estimate(
    const S& s, calculus_real_t<S> a, calculus_real_t<S> b,
    calculus_real_t<S> tolerance = calculus_real_t<S>(-1), boundary bd = boundary::error) {
  (void)tolerance;
  auto ps = detail::form_pieces_on(s, a, b, bd, "integral");
  auto v = detail::polynomial_integral(ps, s.dim());
  if (b < a)
    for (auto& x : v) x = -x;
  return {std::move(v), calculus_real_t<S>(0), ps.size()};
}

/// The integral of a NURBS curve from a to b (integral_estimate's value at its default
/// tolerance).
template <std::floating_point Real>
[[nodiscard]] std::vector<Real> integral(const nurbs<Real>& s, Real a, Real b,
                                         boundary bd = boundary::error) {
  return integral_estimate(s, a, b, Real(-1), bd).value;
}
template <std::floating_point Real>
[[nodiscard]] std::vector<Real> integral(const nurbs<Real>& s) {
  const auto d = s.domain();
  return integral(s, d.lo, d.hi);
}

// ---------------------------------------------------------------------------------------------
// Antiderivatives: F with F' = s and F(domain().lo) = 0, applied k times (k = 0: s itself in
// the returned form).

/// B-spline: degree p + 1 on the knots with both end knots repeated once more, coefficients
/// d_0 = 0, d_{i+1} = d_i + c_i (t_{i+p+1} - t_i) / (p + 1) (from int B_{i,p} =
/// (t_{i+p+1} - t_i) / (p + 1), the scope text's (t_{i+k} - t_i) / k with order k = p + 1);
/// the same recurrence as SciPy's BSpline.antiderivative. Exact for exact Real. O(n dim).
/// @throws invalid_input  k < 0, or a degree above max_elevated_degree
template <scalar Real>
[[nodiscard]] bspline<Real> antiderivative(const bspline<Real>& s, int k = 1) {
  bspline<Real> r = s;
  for (std::size_t i = 0; i < detail::derivative_order(k); ++i)
    r = detail::bspline_antiderivative(r);
  return r;
}
/// Bézier curve of degree n + 1 on [0, 1]: Q_0 = 0, Q_{i+1} = Q_i + P_i / (n + 1).
template <scalar Real>
[[nodiscard]] bezier<Real> antiderivative(const bezier<Real>& s, int k = 1) {
  bezier<Real> r = s;
  for (std::size_t i = 0; i < detail::derivative_order(k); ++i)
    r = detail::bezier_antiderivative(r);
  return r;
}
/// Piecewise polynomial of order + 1 on the same breakpoints: a_{j+1}' = a_j / (j + 1), and the
/// constant of segment k is the integral from x_0 to x_k (so F is continuous, also where s
/// jumps).
template <scalar Real>
[[nodiscard]] ppoly<Real> antiderivative(const ppoly<Real>& s, int k = 1) {
  ppoly<Real> r = s;
  for (std::size_t i = 0; i < detail::derivative_order(k); ++i) r = detail::ppoly_antiderivative(r);
  return r;
}
/// A Hermite spline's antiderivative is quartic, not a cubic Hermite spline: the antiderivative
/// of its piecewise polynomial (the same curve exactly).
template <scalar Real>
[[nodiscard]] ppoly<Real> antiderivative(const hermite_spline<Real>& s, int k = 1) {
  return antiderivative(to_ppoly(s), k);
}
/// A uniform cubic spline's antiderivative is quartic: the antiderivative of its B-spline form
/// (to_bspline(s), exactly its coefficients on the uniform knots), a bspline of degree 4.
template <std::floating_point Real>
[[nodiscard]] bspline<Real> antiderivative(const uniform_cubic_spline<Real>& s, int k = 1) {
  return antiderivative(to_bspline(s), k);
}
/// A NURBS curve has no antiderivative form: the integral of a rational function involves
/// logarithms and arctangents, not a NURBS. Always throws; use integral(c, a, b) or
/// integral_estimate.
/// @throws invalid_input  always
template <scalar Real>
[[noreturn]] void antiderivative(const nurbs<Real>& s, int k = 1) {
  (void)s;
  (void)k;
  throw invalid_input(
      "antiderivative: a NURBS curve has no antiderivative form (a rational function integrates "
      "to logarithms and arctangents, not a NURBS); use integral(c, a, b), which integrates it "
      "by adaptive Gauss-Kronrod with an error estimate");
}

// ---------------------------------------------------------------------------------------------
// Roots and extrema (floating point)

/// Result of solve: the parameters where s = y, and the stretches where s is flat at y.
template <std::floating_point Real>
struct solve_result {
  std::vector<Real> roots;                ///< increasing, each once, none inside an interval
  std::vector<interval<Real>> intervals;  ///< maximal, increasing, disjoint
};

/// Options of solve and roots.
struct solve_options {
  /// The coordinate to solve for (curves: the parameters where coordinate j takes y).
  /// Needed when dim() > 1; 0 for functions.
  std::optional<std::size_t> component{};
  /// Outside the domain, as for integral(): error, clamp (a constant end at the end value),
  /// extrapolate (the end pieces continued), periodic (the pieces of one period repeated:
  /// every root in [a, b], each once, also at the seams).
  boundary bounds = boundary::error;
  /// A breakpoint where s jumps across y (from above y to below it, or back) counts as a root,
  /// as SciPy's PPoly.roots(discontinuity=True).
  bool discontinuity = true;
};

/// Options of extrema.
struct extrema_options {
  std::optional<std::size_t> component{};
  boundary bounds = boundary::error;
  /// Whether the ends of [a, b] count: with true, an end where the function rises away is a
  /// minimum and one where it falls away a maximum. Default false: interior extrema only.
  bool ends = false;
};

/// Result of extrema: parameters, increasing.
template <std::floating_point Real>
struct extrema_result {
  std::vector<Real> minima;
  std::vector<Real> maxima;
};

namespace detail {
/// Forms stored in the power basis (their Bézier pieces carry the conversion's rounding).
template <class S>
inline constexpr bool power_basis_form = std::is_same_v<S, ppoly<calculus_real_t<S>>> ||
                                         std::is_same_v<S, hermite_spline<calculus_real_t<S>>>;

template <calculus_form S>
[[nodiscard]] std::size_t calculus_component(const S& s, const std::optional<std::size_t>& c,
                                             std::string_view what) {
  if (!c) {
    if (s.dim() != 1)
      throw invalid_input(cat(what, ": the curve has dim = ", s.dim(),
                              "; say which coordinate (component = 0 .. ", s.dim() - 1, ")"));
    return 0;
  }
  if (*c >= s.dim())
    throw invalid_input(
        cat(what, ": component = ", *c, " is not a coordinate of a curve with dim = ", s.dim()));
  return *c;
}
}  // namespace detail

/// Every parameter u in [a, b] with s(u) = y (coordinate `component` for curves), and the
/// stretches where s is flat at y.
///
/// Each Bézier piece (NURBS: the numerator w_i (P_i - y), the same sign since weights are
/// positive) is searched by the Bernstein root finder of detail/calculus.hpp: critical points
/// by recursion on the derivative, so the piece is monotone between candidates; a candidate
/// where |s - y| <= tol is a root (double roots, roots at breakpoints), a sign change between
/// candidates is refined by bracketed Newton to the spacing of doubles at u. Here tol =
/// 8 (n + 1) eps max(|P_i|, |y|) on a piece of degree n (its rounding level). A piece whose
/// coefficients all lie within tol of y is flat: an interval. A root at a breakpoint is reported
/// once; roots within 4 ulps of each other are one. Guarantees: every reported root r has
/// |s(r) - y| <= tol or s - y changes sign within a few ulps of r; no root where s - y changes
/// sign is missed; a touching root (even multiplicity) is found when |s - y| <= tol at the
/// computed critical point. a > b is read as [b, a].
/// @throws invalid_input  dim() > 1 without options.component, or a component >= dim()
/// @throws out_of_domain  a or b not finite, or outside the domain with boundary::error
///
///     auto s = splinekit::ppoly<double>({0, 2}, {-1, 0, 1}, 3, 1);  // u^2 - 1
///     auto r = splinekit::solve(s, 0.0, 0.0, 2.0);                   // r.roots == {1}
template <calculus_form S>
requires std::floating_point<calculus_real_t<S>>
[[nodiscard]] solve_result<calculus_real_t<S>> solve(const S& s, calculus_real_t<S> y,
                                                     calculus_real_t<S> a, calculus_real_t<S> b,
                                                     const solve_options& o = {}) {
  using Real = calculus_real_t<S>;
  const std::size_t c = detail::calculus_component(s, o.component, "solve");
  if (!detail::is_finite(y)) throw invalid_input(detail::cat("solve: y = ", y, " is not finite"));
  const auto ps = detail::form_pieces_on(s, a, b, o.bounds, "solve");
  if (ps.empty()) {  // a == b: the one point
    const Real v = s(a, o.bounds)[c];
    const Real tol =
        Real(8) * std::numeric_limits<Real>::epsilon() * std::max(std::abs(v), std::abs(y));
    solve_result<Real> r;
    if (std::abs(v - y) <= tol) r.roots.push_back(a);
    return r;
  }
  auto r = detail::solve_pieces(ps, c, y, o.discontinuity, detail::power_basis_form<S>);
  return {std::move(r.roots), std::move(r.intervals)};
}
/// solve over the whole domain.
template <calculus_form S>
requires std::floating_point<calculus_real_t<S>>
[[nodiscard]] solve_result<calculus_real_t<S>> solve(const S& s, calculus_real_t<S> y,
                                                     const solve_options& o = {}) {
  const auto d = s.domain();
  return solve(s, y, d.lo, d.hi, o);
}
/// The zeros of s over its domain: solve(s, 0).
template <calculus_form S>
requires std::floating_point<calculus_real_t<S>>
[[nodiscard]] solve_result<calculus_real_t<S>> roots(const S& s, const solve_options& o = {}) {
  return solve(s, calculus_real_t<S>(0), o);
}

/// The local minima and maxima of s on [a, b] (coordinate `component` for curves).
///
/// The critical points are the roots of s' on each piece (NURBS: of the numerator N' D - N D'
/// of (N / D)'), found as solve finds roots; between them and at the jumps at breakpoints the
/// function is monotone, and a change from rising to falling is a maximum, from falling to
/// rising a minimum (also at a kink: a breakpoint where s' changes sign). A flat stretch at the
/// top or bottom is reported by its left end; a rise or fall smaller than the rounding level
/// (the tol of solve) is flat. Ends: see extrema_options::ends.
template <calculus_form S>
requires std::floating_point<calculus_real_t<S>>
[[nodiscard]] extrema_result<calculus_real_t<S>> extrema(const S& s, calculus_real_t<S> a,
                                                         calculus_real_t<S> b,
                                                         const extrema_options& o = {}) {
  const std::size_t c = detail::calculus_component(s, o.component, "extrema");
  const auto ps = detail::form_pieces_on(s, a, b, o.bounds, "extrema");
  auto r = detail::extrema_pieces(ps, c, o.ends, detail::power_basis_form<S>);
  return {std::move(r.minima), std::move(r.maxima)};
}
/// extrema over the whole domain.
template <calculus_form S>
requires std::floating_point<calculus_real_t<S>>
[[nodiscard]] extrema_result<calculus_real_t<S>> extrema(const S& s,
                                                         const extrema_options& o = {}) {
  const auto d = s.domain();
  return extrema(s, d.lo, d.hi, o);
}

}  // namespace splinekit
