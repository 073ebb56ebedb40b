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
#include <splinekit/detail/interpolate_cubic.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// How curve points get their parameters u_0 = 0 < ... < u_{n-1} = 1 (The NURBS Book 9.2.1).
enum class parameterization {
  uniform,     ///< u_k = k / (n - 1)
  chord,       ///< steps proportional to |P_k - P_{k-1}| (eq. 9.5)
  centripetal  ///< steps proportional to sqrt|P_k - P_{k-1}| (eq. 9.6)
};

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

/// chord or centripetal parameters in [0, 1] in three passes that vectorize: the chord
/// lengths sqrt(sum of squared differences) a block at a time, each block's running sum, then
/// the division by the total. Unscaled squares are exact enough only where no square
/// overflows and the largest is far from underflow (a sum of squares in [min / eps^2, max]):
/// false (u unspecified) when a chord's square falls outside that range, or is not a number,
/// which covers non-finite and equal consecutive points, or when two parameters coincide
/// after the division: curve_parameters then takes the careful path, which throws its error.
template <std::floating_point Real, std::size_t Dim = 0>
[[nodiscard]] bool chord_parameters(std::span<const Real> points, std::size_t dim,
                                    parameterization kind, std::vector<Real>& u) {
  const std::size_t d = Dim != 0 ? Dim : dim;
  const std::size_t n = points.size() / d;
  constexpr Real eps = std::numeric_limits<Real>::epsilon();
  const Real lo = std::numeric_limits<Real>::min() / (eps * eps),
             hi = std::numeric_limits<Real>::max();
  const bool chord = kind == parameterization::chord;
  u.resize(n);
  Real* v = u.data();
  const Real* p = points.data();
  v[0] = Real(0);
  Real sum(0);
  unsigned bad = 0;
  constexpr std::size_t block = 256;
  for (std::size_t i0 = 1; i0 < n; i0 += block) {
    const std::size_t i1 = std::min(n, i0 + block);
    for (std::size_t i = i0; i < i1; ++i) {
      Real s(0);
      for (std::size_t c = 0; c < d; ++c) {
        const Real e = p[i * d + c] - p[(i - 1) * d + c];
        s += e * e;
      }
      bad |= static_cast<unsigned>(!(s >= lo && s <= hi));
      const Real l = std::sqrt(s);
      v[i] = chord ? l : std::sqrt(l);
    }
    for (std::size_t i = i0; i < i1; ++i) {
      sum += v[i];
      v[i] = sum;
    }
  }
  if (bad != 0) return false;
  const Real total = v[n - 1];
  for (std::size_t i = 1; i + 1 < n; ++i) v[i] /= total;
  v[n - 1] = Real(1);
  for (std::size_t i = 1; i < n; ++i) bad |= static_cast<unsigned>(!(v[i] > v[i - 1]));
  return bad == 0;
}

}  // namespace detail

/// Parameters in [0, 1] for curve points (flat, dim values each).
/// @throws invalid_input  fewer than 2 points, non-finite values, two consecutive equal points
///         for chord or centripetal (named by index), chord/centripetal with an exact Real.
template <scalar Real>
[[nodiscard]] std::vector<Real> curve_parameters(std::span<const Real> points, std::size_t dim,
                                                 parameterization kind) {
  if (dim == 0) throw invalid_input("dim = 0: points need at least one coordinate");
  if (points.size() % dim != 0)
    throw invalid_input(
        detail::cat("points has ", points.size(), " values, not a multiple of dim = ", dim));
  const std::size_t n = points.size() / dim;
  if (n < 2) throw invalid_input(detail::cat("interpolation needs at least 2 points, got ", n));
  if constexpr (std::floating_point<Real>) {
    if (kind != parameterization::uniform) {
      std::vector<Real> u;
      const bool done = dim == 3   ? detail::chord_parameters<Real, 3>(points, dim, kind, u)
                        : dim == 2 ? detail::chord_parameters<Real, 2>(points, dim, kind, u)
                        : dim == 1 ? detail::chord_parameters<Real, 1>(points, dim, kind, u)
                                   : detail::chord_parameters<Real>(points, dim, kind, u);
      if (done) return u;
    }
  }
  detail::require_finite_points(points, dim, "points");
  std::vector<Real> u(n, Real(0));
  if (kind == parameterization::uniform) {
    for (std::size_t i = 0; i < n; ++i)
      u[i] = detail::from_int<Real>(i) / detail::from_int<Real>(n - 1);
    return u;
  }
  if constexpr (std::floating_point<Real>) {
    for (std::size_t i = 1; i < n; ++i) {
      Real big(0), s(0);
      for (std::size_t c = 0; c < dim; ++c)
        big = std::max(big, std::abs(points[i * dim + c] - points[(i - 1) * dim + c]));
      if (!(big > Real(0)))
        throw invalid_input(detail::cat("points[", i - 1, "] and points[", i,
                                        "] are equal; chord-length and centripetal parameters "
                                        "need distinct consecutive points"));
      for (std::size_t c = 0; c < dim; ++c) {
        const Real r = (points[i * dim + c] - points[(i - 1) * dim + c]) / big;
        s += r * r;
      }
      const Real d = big * std::sqrt(s);
      u[i] = u[i - 1] + (kind == parameterization::chord ? d : std::sqrt(d));
    }
    const Real total = u[n - 1];
    for (std::size_t i = 1; i + 1 < n; ++i) u[i] /= total;
    u[n - 1] = Real(1);
    for (std::size_t i = 1; i < n; ++i)
      if (!(u[i] > u[i - 1]))
        throw numerical_error(detail::cat("points[", i - 1, "] and points[", i,
                                          "] are too close: their parameters ", u[i - 1], " and ",
                                          u[i], " coincide"));
    return u;
  } else {
    throw invalid_input(
        "chord-length and centripetal parameters need square roots: use a "
        "floating-point type or parameterization::uniform");
  }
}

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

  if constexpr (std::floating_point<Real>) {
    if (solver == interpolation_solver::any && degree == 3 && ns + ne == 0) {
      std::vector<Real> cp;
      if (is_not_a_knot_cubic(knots, x)) {
        const bool done = dim == 3   ? interpolate_cubic_not_a_knot<Real, 3>(knots, x, y, dim, cp)
                          : dim == 2 ? interpolate_cubic_not_a_knot<Real, 2>(knots, x, y, dim, cp)
                          : dim == 1 ? interpolate_cubic_not_a_knot<Real, 1>(knots, x, y, dim, cp)
                                     : interpolate_cubic_not_a_knot<Real>(knots, x, y, dim, cp);
        if (done) return bspline<Real>(std::move(knots), std::move(cp), dim);
      }
      // Any other cubic knots: banded elimination without pivoting (totally positive).
      const bool banded = dim == 3   ? interpolate_cubic_banded<Real, 3>(knots, x, y, cp)
                          : dim == 2 ? interpolate_cubic_banded<Real, 2>(knots, x, y, cp)
                          : dim == 1 ? interpolate_cubic_banded<Real, 1>(knots, x, y, cp)
                                     : false;
      if (banded) return bspline<Real>(std::move(knots), std::move(cp), dim);
      const bool done = dim == 3   ? interpolate_cubic_values<Real, 3>(knots, x, y, dim, cp)
                        : dim == 2 ? interpolate_cubic_values<Real, 2>(knots, x, y, dim, cp)
                        : dim == 1 ? interpolate_cubic_values<Real, 1>(knots, x, y, dim, cp)
                                   : interpolate_cubic_values<Real>(knots, x, y, dim, cp);
      if (done) return bspline<Real>(std::move(knots), std::move(cp), dim);
    }
    if (solver == interpolation_solver::any && degree == 3 && ns == 1 && ne == 1 &&
        is_augmented_cubic(knots, x)) {
      std::vector<Real> cp;
      const auto& s0 = options.start[0];
      const auto& s1 = options.end[0];
      const std::span<const Real> v0(s0.value), v1(s1.value);
      const bool done =
          dim == 3
              ? interpolate_cubic_ends<Real, 3>(knots, x, y, dim, s0.order, v0, s1.order, v1, cp)
          : dim == 2
              ? interpolate_cubic_ends<Real, 2>(knots, x, y, dim, s0.order, v0, s1.order, v1, cp)
          : dim == 1
              ? interpolate_cubic_ends<Real, 1>(knots, x, y, dim, s0.order, v0, s1.order, v1, cp)
              : interpolate_cubic_ends<Real>(knots, x, y, dim, s0.order, v0, s1.order, v1, cp);
      if (done) return bspline<Real>(std::move(knots), std::move(cp), dim);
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
  for (std::size_t i = 0; i < m; ++i) {
    first[i] = knots.find_span(x[rows[i].point]) - p;
    kl = std::max(kl, i > first[i] ? i - first[i] : 0);
    ku = std::max(ku, first[i] + p > i ? first[i] + p - i : 0);
  }
  detail::banded_matrix<Real> a(m, kl, ku);
  std::vector<Real> b(m * dim);
  std::vector<Real> ders((p + 1) * (p + 1));
  for (std::size_t i = 0; i < m; ++i) {
    const auto& rw = rows[i];
    const Real u = x[rw.point];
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
  return bspline<Real>(std::move(knots), std::move(b), dim);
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
/// dimensions a totally positive banded one, also solved without pivoting. The results agree
/// with the pivoting solve's to rounding (both backward stable).
/// Exact for exact Real. With knot_placement::scipy the result equals SciPy 1.10's
/// make_interp_spline(x, y, k=degree, bc_type=...) (see docs/interpolation_and_fitting.md).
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
[[nodiscard]] bspline<Real> interpolate(std::span<const Real> x, std::span<const Real> y,
                                        std::size_t dim,
                                        const interpolation_options<Real>& options = {}) {
  if (dim == 0) throw invalid_input("dim = 0: values need at least one coordinate");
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
[[nodiscard]] bspline<Real> interpolate_curve(std::span<const Real> points, std::size_t dim,
                                              parameterization kind = parameterization::chord,
                                              const interpolation_options<Real>& options = {}) {
  const auto u = curve_parameters(points, dim, kind);
  // curve_parameters has checked the points and made u finite and strictly increasing: the
  // checks interpolate() would repeat cannot fail.
  return detail::interpolate_checked<Real>(std::span<const Real>(u), points, dim, options);
}

}  // namespace splinekit
