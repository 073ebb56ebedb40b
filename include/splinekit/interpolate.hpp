// SPDX-License-Identifier: MIT
#pragma once
// Global B-spline interpolation of any degree: through data y(x) or through points of a curve
// (uniform, chord-length or centripetal parameters), with knots by averaging (The NURBS Book,
// eq. 9.8), SciPy's make_interp_spline defaults, or given; optional end derivatives. Solved
// by a banded LU in O(n) (tridiagonal elimination for SciPy's cubic knots). Returns
// bspline<Real>.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/banded.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/interpolate.hpp>
#include <splinekit/detail/interpolate_cubic.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// Where interpolate() puts the knots.
enum class knot_placement {
  /// Clamped; interior knots average p consecutive parameters (The NURBS Book eq. 9.8). With
  /// end derivatives the parameter list is first extended by repeating u_0 once per start
  /// condition and u_{n-1} once per end condition (as eq. 9.21 does for one derivative).
  averaging,
  /// SciPy 1.10 make_interp_spline's choice: odd p without derivatives: knots at the data with
  /// the first and last (p - 1) / 2 interior ones removed (not-a-knot); even p: midpoints of
  /// the data with p / 2 removed at each end (SciPy does this for p = 2 and raises for even
  /// p >= 4; splinekit extends the rule); with exactly p - 1 end derivatives: the data
  /// themselves, ends of multiplicity p + 1 (SciPy's _augknt).
  scipy,
  /// interpolation_options::knots, any valid knot vector with the right count.
  given
};

/// An end condition of interpolate(): the derivative of the given order (1..degree) at the
/// first or last parameter equals `value` (dim values).
template <scalar Real>
struct end_derivative {
  int order = 1;
  std::vector<Real> value{};
};

/// Options of interpolate() and interpolate_curve().
template <scalar Real>
struct interpolation_options {
  int degree = 3;
  knot_placement placement = knot_placement::averaging;
  /// The full knot vector for knot_placement::given (n + conditions + degree + 1 values).
  std::vector<Real> knots{};
  /// Derivative conditions at the first and the last parameter.
  std::vector<end_derivative<Real>> start{}, end{};
};

namespace detail {

template <scalar Real>
void check_end_derivatives(const std::vector<end_derivative<Real>>& d, int degree, std::size_t dim,
                           const char* name) {
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i].order < 1 || d[i].order > degree)
      throw invalid_input(
          cat(name, "[", i, "].order = ", d[i].order, " must lie in [1, degree = ", degree, "]"));
    if (d[i].value.size() != dim)
      throw invalid_input(
          cat(name, "[", i, "].value has ", d[i].value.size(), " values; expected dim = ", dim));
    require_finite(std::span<const Real>(d[i].value), cat(name, "[", i, "].value"));
    for (std::size_t j = 0; j < i; ++j)
      if (d[j].order == d[i].order)
        throw invalid_input(
            cat(name, "[", j, "] and ", name, "[", i, "] both give derivative ", d[i].order));
  }
}

}  // namespace detail

/// The knot vector interpolate() uses for parameters x (strictly increasing), degree p, and
/// `start` + `end` derivative conditions (knot_placement::given is not handled here).
/// @throws invalid_input  too few parameters for the degree, or knot_placement::scipy with a
///         number of end derivatives other than 0 or p - 1.
template <scalar Real>
[[nodiscard]] knot_vector<Real> interpolation_knots(std::span<const Real> x, int degree,
                                                    knot_placement placement, std::size_t start = 0,
                                                    std::size_t end = 0) {
  if (degree < 1) throw invalid_input(detail::cat("degree = ", degree, " must be >= 1"));
  const auto p = static_cast<std::size_t>(degree);
  const std::size_t n = x.size(), r = start + end;
  if (n + r < p + 1 || n < 2)
    throw invalid_input(detail::cat("degree ", degree, " needs at least ", p + 1,
                                    " conditions (points + end derivatives), got ", n, " + ", r));
  if (placement == knot_placement::averaging) {
    // p conditions at one end repeat its parameter p + 1 times in the averaged list, so the
    // first interior knot would fall on the end and exceed multiplicity p + 1 (a message
    // about knots the caller never passed): said up front, with what to do instead.
    if (start >= p || end >= p)
      throw invalid_input(
          detail::cat("knot_placement::averaging takes at most degree - 1 = ", p - 1,
                      " end derivative(s) per end, got ", start, " at the start and ", end,
                      " at the end for degree ", degree,
                      ": give fewer, raise the degree, or pass the knots (knot_placement::given, ",
                      n + r + p + 1, " values)"));
    std::vector<Real> ext;
    ext.reserve(n + r);
    ext.insert(ext.end(), start, x.front());
    ext.insert(ext.end(), x.begin(), x.end());
    ext.insert(ext.end(), end, x.back());
    return knot_vector<Real>::averaging(std::span<const Real>(ext), degree);
  }
  if (placement != knot_placement::scipy)
    throw invalid_input(
        "interpolation_knots: knot_placement::given takes the knots from the options");
  std::vector<Real> t;
  t.reserve(n + r + p + 1);
  t.assign(p + 1, x.front());
  if (r == p - 1) {  // SciPy's _augknt: every data point a knot
    t.resize(p);
    t.insert(t.end(), x.begin(), x.end());
  } else if (r != 0) {
    throw invalid_input(
        detail::cat("knot_placement::scipy with end derivatives needs degree - 1 = ", p - 1,
                    " of them (as SciPy), got ", r, "; use knot_placement::averaging"));
  } else if (p % 2 == 1) {  // not-a-knot: drop (p - 1) / 2 interior data points at each end
    const std::size_t m = (p - 1) / 2;
    if (n > 2 * m + 2) t.insert(t.end(), x.begin() + (m + 1), x.end() - (m + 1));
  } else {  // midpoints, p / 2 dropped at each end
    const std::size_t m = p / 2;
    for (std::size_t j = m; j + 1 + m < n; ++j) t.push_back((x[j] + x[j + 1]) / Real(2));
  }
  t.insert(t.end(), (r == p - 1) ? p : p + 1, x.back());
  return knot_vector<Real>(std::move(t), degree);
}

namespace detail {

/// Which solver interpolate_checked() may use: the cubic fast path where it applies (the
/// default), or always the generic one (for the tests that compare the two bit for bit).
enum class interpolation_solver { any, generic };

/// The B-spline of the solved control points, its ends exactly the first and last points:
/// where the knots are clamped at x_0 (or x_{n-1}) the curve there is its first (last)
/// control point, whose collocation row reads P = y exactly; the solvers round it (by an
/// ulp; issue 19), the other rows are unchanged to rounding.
template <scalar Real>
[[nodiscard]] bspline<Real> interpolant_with_ends(knot_vector<Real> knots, std::vector<Real> cp,
                                                  std::span<const Real> x, std::span<const Real> y,
                                                  std::size_t dim) {
  const auto p = static_cast<std::size_t>(knots.degree());
  const std::size_t nt = knots.size(), n = x.size(), m = cp.size() / dim;
  if (knots[0] == knots[p] && x.front() == knots[p])
    for (std::size_t c = 0; c < dim; ++c) cp[c] = y[c];
  if (knots[nt - 1] == knots[nt - 1 - p] && x.back() == knots[nt - 1])
    for (std::size_t c = 0; c < dim; ++c) cp[(m - 1) * dim + c] = y[(n - 1) * dim + c];
  return {std::move(knots), std::move(cp), dim};
}

/// interpolate() after x (finite, strictly increasing) and y (finite, x.size() * dim values)
/// have been checked; every other check and exception as interpolate().
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_checked(
    std::span<const Real> x, std::span<const Real> y, std::size_t dim,
    const interpolation_options<Real>& options,
    interpolation_solver solver = interpolation_solver::any) {
  const int degree = options.degree;
  if (degree < 1) throw invalid_input(detail::cat("degree = ", degree, " must be >= 1"));
  detail::check_end_derivatives(options.start, degree, dim, "start");
  detail::check_end_derivatives(options.end, degree, dim, "end");
  const std::size_t n = x.size(), ns = options.start.size(), ne = options.end.size();
  const std::size_t m = n + ns + ne;  // unknowns
  const auto p = static_cast<std::size_t>(degree);
  auto knots = options.placement == knot_placement::given
                   ? knot_vector<Real>(options.knots, degree)
                   : interpolation_knots(x, degree, options.placement, ns, ne);
  if (knots.count() != m)
    throw invalid_input(detail::cat(
        knots.size(), " knots of degree ", degree, " give ", knots.count(), " control points, but ",
        n, " points and ", ns + ne, " end derivatives need ", m, " (", m + p + 1, " knots)"));
  const auto dom = knots.domain();
  if (!(dom.lo <= x.front() && x.back() <= dom.hi))
    throw invalid_input(detail::cat("x spans [", x.front(), ", ", x.back(),
                                    "], outside the knots' domain [", dom.lo, ", ", dom.hi, "]"));

  // The cubic solvers below (W5) run compiled for the CPU's level (dispatch.hpp: isa_invoke;
  // the same bits at every level).
  if constexpr (std::floating_point<Real>) {
    if (solver == interpolation_solver::any && degree == 3 && ns + ne == 0) {
      std::vector<Real> cp;
      if (is_not_a_knot_cubic(knots, x)) {
        const bool done = isa_invoke([&] {
          return dim == 3   ? interpolate_cubic_not_a_knot<Real, 3>(knots, x, y, dim, cp)
                 : dim == 2 ? interpolate_cubic_not_a_knot<Real, 2>(knots, x, y, dim, cp)
                 : dim == 1 ? interpolate_cubic_not_a_knot<Real, 1>(knots, x, y, dim, cp)
                            : interpolate_cubic_not_a_knot<Real>(knots, x, y, dim, cp);
        });
        if (done) return interpolant_with_ends(std::move(knots), std::move(cp), x, y, dim);
      }
      // Any other cubic knots: banded elimination without pivoting (totally positive).
      const bool banded = isa_invoke([&] {
        return dim == 3   ? interpolate_cubic_banded<Real, 3>(knots, x, y, cp)
               : dim == 2 ? interpolate_cubic_banded<Real, 2>(knots, x, y, cp)
               : dim == 1 ? interpolate_cubic_banded<Real, 1>(knots, x, y, cp)
                          : false;
      });
      if (banded) return interpolant_with_ends(std::move(knots), std::move(cp), x, y, dim);
      const bool done = isa_invoke([&] {
        return dim == 3   ? interpolate_cubic_values<Real, 3>(knots, x, y, dim, cp)
               : dim == 2 ? interpolate_cubic_values<Real, 2>(knots, x, y, dim, cp)
               : dim == 1 ? interpolate_cubic_values<Real, 1>(knots, x, y, dim, cp)
                          : interpolate_cubic_values<Real>(knots, x, y, dim, cp);
      });
      if (done) return interpolant_with_ends(std::move(knots), std::move(cp), x, y, dim);
    }
    if (solver == interpolation_solver::any && degree == 3 && ns == 1 && ne == 1 &&
        is_augmented_cubic(knots, x)) {
      std::vector<Real> cp;
      const auto& s0 = options.start[0];
      const auto& s1 = options.end[0];
      const std::span<const Real> v0(s0.value), v1(s1.value);
      const bool done = isa_invoke([&] {
        return dim == 3 ? interpolate_cubic_ends<Real, 3>(knots, x, y, dim, s0.order, v0, s1.order,
                                                          v1, cp)
               : dim == 2 ? interpolate_cubic_ends<Real, 2>(knots, x, y, dim, s0.order, v0,
                                                            s1.order, v1, cp)
               : dim == 1
                   ? interpolate_cubic_ends<Real, 1>(knots, x, y, dim, s0.order, v0, s1.order, v1,
                                                     cp)
                   : interpolate_cubic_ends<Real>(knots, x, y, dim, s0.order, v0, s1.order, v1, cp);
      });
      if (done) return interpolant_with_ends(std::move(knots), std::move(cp), x, y, dim);
    }
    // Any other degree 2..7: elimination without pivoting (totally positive), the pivoting
    // solver below when a pivot is tiny (detail/interpolate.hpp).
    if (solver == interpolation_solver::any) {
      std::vector<Real> cp;
      if (interpolate_unpivoted_any(knots, x, y, dim, options.start, options.end, cp))
        return interpolant_with_ends(std::move(knots), std::move(cp), x, y, dim);
    }
  } else {
    (void)solver;
  }

  // Rows: value at x_0, start derivatives, values x_1..x_{n-2}, end derivatives, value x_{n-1}.
  struct row {
    std::size_t point;  // abscissa index
    int order;
    const std::vector<Real>* value;  // derivative value, or nullptr for y
  };
  std::vector<row> rows;
  rows.reserve(m);
  rows.push_back({0, 0, nullptr});
  for (const auto& d : options.start) rows.push_back({0, d.order, &d.value});
  for (std::size_t i = 1; i + 1 < n; ++i) rows.push_back({i, 0, nullptr});
  for (const auto& d : options.end) rows.push_back({n - 1, d.order, &d.value});
  rows.push_back({n - 1, 0, nullptr});

  std::vector<std::size_t> first(m);
  std::size_t kl = 0, ku = 0;
  // The rows' abscissas never decrease: each span is found by walking on from the previous
  // one, which gives find_span's span (the first knot above u, minus one; the last span at
  // and beyond its end) without a binary search per row (a third of a k = 5 build).
  const auto t = knots.values();
  const std::size_t last_span = knots.find_span(t.back());
  std::size_t span = knots.find_span(x[rows[0].point]);
  for (std::size_t i = 0; i < m; ++i) {
    const Real& u = x[rows[i].point];
    while (span < last_span && !(u < t[span + 1])) ++span;
    first[i] = span - p;
    kl = std::max(kl, i > first[i] ? i - first[i] : 0);
    ku = std::max(ku, first[i] + p > i ? first[i] + p - i : 0);
  }
  detail::banded_matrix<Real> a(m, kl, ku);
  std::vector<Real> b(m * dim);
  std::vector<Real> ders((p + 1) * (p + 1));
  for (std::size_t i = 0; i < m; ++i) {
    const auto& rw = rows[i];
    const Real u = x[rw.point];
    if (rw.order == 0)  // a data row: the values alone (the same operations, the same bits)
      basis_functions(knots, first[i] + p, u, std::span<Real>(ders).first(p + 1));
    else
      basis_derivatives(knots, first[i] + p, u, rw.order, std::span<Real>(ders));
    const auto o = static_cast<std::size_t>(rw.order);
    for (std::size_t j = 0; j <= p; ++j) {
      const Real v = ders[o * (p + 1) + j];
      if (v == Real(0)) continue;
      a.at(i, first[i] + j) = v;
    }
    for (std::size_t c = 0; c < dim; ++c)
      b[i * dim + c] = rw.value ? (*rw.value)[c] : y[rw.point * dim + c];
  }
  detail::banded_lu_solve(a, std::span<Real>(b), dim, "B-spline interpolation");
  return interpolant_with_ends(std::move(knots), std::move(b), x, y, dim);
}

}  // namespace detail

/// The B-spline of the given degree through (x[i], y[i]) (y: dim values per abscissa) with the
/// options' end derivatives: s(x_i) = y_i exactly in exact arithmetic, to rounding otherwise.
///
/// Collocation rows (values, then derivative rows at the ends) are solved by Gaussian
/// elimination with partial pivoting inside the band; build O(n p^2 dim) time, O(n p) memory.
/// Cubic splines whose interior knots are the data sites (knot_placement::scipy without end
/// derivatives, or with one derivative of order 1 or 2 at each end) have a totally positive,
/// tridiagonal system after its end rows, solved without pivoting (stable for such matrices)
/// in O(n dim) time and n extra values; other cubic ones without end derivatives in 1 to 3
/// dimensions a totally positive banded one, also solved without pivoting; degrees 2 to 7
/// otherwise (floating point, 1 to 3 dimensions, any end derivatives) by elimination without
/// pivoting as well, handing the system to the pivoting solve when a pivot is tiny relative
/// to its row (detail/interpolate.hpp). The results agree with the pivoting solve's to rounding
/// (both backward stable). Exact for exact Real. With knot_placement::scipy the result equals
/// SciPy 1.10's make_interp_spline(x, y, k=degree, bc_type=...) (see
/// docs/interpolation_and_fitting.md).
/// @param x  finite, strictly increasing (the message says duplicate or unsorted, and where)
/// @throws invalid_input   sizes, degree < 1, too few points for the degree, bad end
///         derivatives (order outside [1, degree], repeated order, wrong size), given knots of
///         the wrong count or whose domain does not contain [x_0, x_{n-1}].
/// @throws numerical_error  a singular collocation system (e.g. knots violating the
///         Schoenberg-Whitney condition): the message gives the pivot and the tolerance.
///
///     std::vector<double> x{0, 1, 2.5, 3, 4}, y{0, 1, 0, 2, 1};
///     auto s = splinekit::interpolate<double>(x, y, 1, {.placement =
///     splinekit::knot_placement::scipy}); double v = s(2.5)[0];  // 0
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., sec. 9.2; de Boor, "A Practical Guide
/// to Splines", ch. XIII.
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    const interpolation_options<std::type_identity_t<Real>>& options = {}) {
  detail::require_dim(dim, "y");
  detail::require_increasing(x, "x");
  if (y.size() != x.size() * dim)
    throw invalid_input(detail::cat("y has ", y.size(), " values; ", x.size(), " abscissas in dim ",
                                    dim, " need ", x.size() * dim));
  detail::require_finite_points(y, dim, "y");
  return detail::interpolate_checked(x, y, dim, options);
}

/// The interpolating B-spline curve through points (flat, dim values each) on the parameters
/// of `kind` in [0, 1]; see interpolate() for options, guarantees and errors.
///
///     std::vector<double> p{0, 0, 1, 2, 3, 2, 4, 0};
///     auto c = splinekit::interpolate_curve<double>(p, 2,
///     splinekit::parameterization::centripetal);
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_curve(
    std::span<const Real> points, std::size_t dim,
    parameterization kind = parameterization::chord_length,
    const interpolation_options<std::type_identity_t<Real>>& options = {}) {
  const auto u = curve_parameters(points, dim, kind);
  // curve_parameters has checked the points and made u finite and strictly increasing: the
  // checks interpolate() would repeat cannot fail.
  return detail::interpolate_checked<Real>(std::span<const Real>(u), points, dim, options);
}

/// interpolate and interpolate_curve deduce Real from a std::vector as well (one rule for
/// every constructor: docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate(
    const std::vector<Real>& x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    const interpolation_options<std::type_identity_t<Real>>& options = {}) {
  return interpolate(std::span<const Real>(x), y, dim, options);
}
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_curve(
    const std::vector<Real>& points, std::size_t dim,
    parameterization kind = parameterization::chord_length,
    const interpolation_options<std::type_identity_t<Real>>& options = {}) {
  return interpolate_curve(std::span<const Real>(points), dim, kind, options);
}

}  // namespace splinekit
