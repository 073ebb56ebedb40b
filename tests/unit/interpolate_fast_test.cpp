// SPDX-License-Identifier: MIT
// The cubic fast paths of interpolate() (detail/interpolate_cubic.hpp) against the generic
// banded path: the pivoting window path gives the same control points, span lookup and errors;
// the not-a-knot path (tridiagonal, no pivoting, from both ends) the same control points to
// rounding.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <splinekit/interpolate.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using splinekit::knot_placement;
using splinekit::detail::interpolation_solver;

template <class T>
std::vector<T> random_points(std::size_t n, std::size_t dim, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<T> p(n * dim);
  for (auto& v : p) v = static_cast<T>(d(gen));
  return p;
}

template <class T>
class interpolate_fast_test : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(interpolate_fast_test, reals);

// The fast path performs the generic path's operations in the same order, so without FMA
// contraction (the default x86-64 test build has no FMA) the results are bitwise equal. Where
// the compiler may contract a - b*c into fma differently in the two paths, they agree to
// rounding: 64 ulp of the largest control point (the system is well conditioned; observed
// differences are a few ulp).
template <class T>
void expect_same(std::span<const T> fast, std::span<const T> generic) {
  ASSERT_EQ(fast.size(), generic.size());
  T scale(0);
  for (const T v : generic) scale = std::max(scale, std::abs(v));
#if defined(__FMA__) || defined(__FP_FAST_FMA)
  const T tol = 64 * std::numeric_limits<T>::epsilon() * scale;
#else
  const T tol(0);
#endif
  for (std::size_t i = 0; i < fast.size(); ++i)
    EXPECT_NEAR(fast[i], generic[i], tol) << "i = " << i;
}

// The paths without pivoting (tridiagonal: not-a-knot, or one derivative at each end; banded:
// other knots) solve the same system as the generic path by another elimination (no
// pivoting, no row scaling, basis values in closed form or across rows), so the two agree to
// rounding, not bit for bit. Both are backward stable for these totally positive matrices,
// but their forward errors scale with the condition number, which random 1-D chord
// parameters make large (steps of 1e-7 next to 1e-2: both paths then err by 1e-4 in float).
// So the claim tested is accuracy, against the same system solved by the generic path in a
// wider type (double for float, long double for double): the fast result's error is at most
// 8 times the generic one's plus 16 eps of the largest control point. Observed in these
// tests: with 2-D to 4-D points both errors stay within 14 eps; in the 1-D cases whose
// generic error exceeds 16 eps (up to 500 eps) the fast error is 0.03 to 5.3 times the
// generic one (the 5.3: the banded path, averaged knots, float, n = 64; the tridiagonal paths
// stay within 3 times). Independently of the conditioning, the result must interpolate the
// data to a few eps (backward error, expect_interpolates).
template <class T>
using wider = std::conditional_t<std::is_same_v<T, float>, double, long double>;

template <class T>
void expect_as_accurate(std::span<const T> fast, std::span<const T> generic, std::span<const T> u,
                        std::span<const T> pts, std::size_t dim,
                        const splinekit::interpolation_options<T>& o) {
  using W = wider<T>;
  ASSERT_EQ(fast.size(), generic.size());
  const std::vector<W> uw(u.begin(), u.end()), pw(pts.begin(), pts.end());
  splinekit::interpolation_options<W> ow;
  ow.degree = o.degree;
  ow.placement = o.placement;
  ow.knots.assign(o.knots.begin(), o.knots.end());
  for (const auto& e : o.start) ow.start.push_back({e.order, {e.value.begin(), e.value.end()}});
  for (const auto& e : o.end) ow.end.push_back({e.order, {e.value.begin(), e.value.end()}});
  const auto ref =
      splinekit::detail::interpolate_checked<W>(uw, pw, dim, ow, interpolation_solver::generic);
  const auto r = ref.control_points();
  ASSERT_EQ(r.size(), fast.size());
  W scale(0), ef(0), eg(0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    scale = std::max(scale, std::abs(r[i]));
    ef = std::max(ef, std::abs(W(fast[i]) - r[i]));
    eg = std::max(eg, std::abs(W(generic[i]) - r[i]));
  }
  EXPECT_LE(ef, 8 * eg + 16 * W(std::numeric_limits<T>::epsilon()) * scale)
      << "generic error " << eg << ", scale " << scale;
}

// |s(u_i) - p_i| <= 16 eps max|c|: the solve's residual plus de Boor's rounding.
template <class T>
void expect_interpolates(const splinekit::bspline<T>& s, std::span<const T> u,
                         std::span<const T> pts) {
  const std::size_t dim = s.dim();
  T scale(0);
  for (const T v : s.control_points()) scale = std::max(scale, std::abs(v));
  const T tol = 16 * std::numeric_limits<T>::epsilon() * scale;
  std::vector<T> out(dim);
  for (std::size_t i = 0; i < u.size(); ++i) {
    s.eval(u[i], out);
    for (std::size_t c = 0; c < dim; ++c)
      EXPECT_NEAR(out[c], pts[i * dim + c], tol) << "i = " << i << " c = " << c;
  }
}

TYPED_TEST(interpolate_fast_test, equals_the_generic_path) {
  using T = TypeParam;
  for (const std::size_t dim : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}})
    for (const std::size_t n : {std::size_t{4}, std::size_t{5}, std::size_t{6}, std::size_t{7},
                                std::size_t{9}, std::size_t{64}, std::size_t{2000}})
      for (const auto placement : {knot_placement::scipy, knot_placement::averaging})
        for (const auto kind :
             {splinekit::parameterization::chord_length, splinekit::parameterization::uniform}) {
          SCOPED_TRACE(::testing::Message() << "dim " << dim << " n " << n << " placement "
                                            << static_cast<int>(placement));
          const auto pts = random_points<T>(n, dim, static_cast<unsigned>(n * 7 + dim));
          const auto u = splinekit::curve_parameters<T>(pts, dim, kind);
          splinekit::interpolation_options<T> o;
          o.placement = placement;
          const auto knots = splinekit::interpolation_knots<T>(u, 3, placement);
          std::vector<T> cp;
          // The fast path must apply to every such system (it is the one W5 measures).
          const bool fast = splinekit::detail::interpolate_cubic_values<T>(knots, u, pts, dim, cp);
          ASSERT_TRUE(fast);
          const auto g = splinekit::detail::interpolate_checked<T>(u, pts, dim, o,
                                                                   interpolation_solver::generic);
          // both with the interpolant's exact end points (interpolant_with_ends, issue 19)
          const auto fast_curve = splinekit::detail::interpolant_with_ends<T>(
              knots, cp, std::span<const T>(u), std::span<const T>(pts), dim);
          expect_same<T>(fast_curve.control_points(), g.control_points());
          const auto s = splinekit::interpolate_curve<T>(pts, dim, kind, o);
          // Not-a-knot knots (SciPy's, and the averaged ones of uniform parameters wherever the
          // average of three equally spaced values rounds to the middle one) take the
          // tridiagonal path from 8 points on, other knots in 1 to 3 dimensions the banded one
          // without pivoting; only the rest (here 4-D) takes the pivoting window path.
          const bool tridiagonal = n >= 8 && splinekit::detail::is_not_a_knot_cubic<T>(knots, u);
          if (tridiagonal || dim <= 3) {
            if (!tridiagonal) {
              std::vector<T> cb;
              const bool banded =
                  dim == 3   ? splinekit::detail::interpolate_cubic_banded<T, 3>(knots, u, pts, cb)
                  : dim == 2 ? splinekit::detail::interpolate_cubic_banded<T, 2>(knots, u, pts, cb)
                             : splinekit::detail::interpolate_cubic_banded<T, 1>(knots, u, pts, cb);
              ASSERT_TRUE(banded);
              expect_as_accurate<T>(cb, g.control_points(), u, pts, dim, o);
            }
            expect_as_accurate<T>(s.control_points(), g.control_points(), u, pts, dim, o);
            expect_interpolates<T>(s, u, pts);
          } else {
            expect_same<T>(s.control_points(), g.control_points());
          }
          EXPECT_EQ(s.knots(), g.knots());
        }
}

TYPED_TEST(interpolate_fast_test, not_a_knot_path_applies_to_scipy_knots) {
  using T = TypeParam;
  for (const std::size_t dim : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}})
    for (const std::size_t n : {std::size_t{6}, std::size_t{7}, std::size_t{8}, std::size_t{9},
                                std::size_t{10}, std::size_t{11}, std::size_t{64}, std::size_t{65},
                                std::size_t{130}, std::size_t{131}, std::size_t{2000}}) {
      SCOPED_TRACE(::testing::Message() << "dim " << dim << " n " << n);
      const auto pts = random_points<T>(n, dim, static_cast<unsigned>(n * 11 + dim));
      const auto u =
          splinekit::curve_parameters<T>(pts, dim, splinekit::parameterization::chord_length);
      const auto scipy = splinekit::interpolation_knots<T>(u, 3, knot_placement::scipy);
      const auto avg = splinekit::interpolation_knots<T>(u, 3, knot_placement::averaging);
      EXPECT_EQ(splinekit::detail::is_not_a_knot_cubic<T>(scipy, u), n >= 6);
      EXPECT_FALSE(splinekit::detail::is_not_a_knot_cubic<T>(avg, u));
      std::vector<T> cp;
      const bool done = splinekit::detail::interpolate_cubic_not_a_knot<T>(scipy, u, pts, dim, cp);
      EXPECT_EQ(done, n >= 8);  // smaller systems are left to the pivoting window path
      if (!done) continue;
      splinekit::interpolation_options<T> o;
      o.placement = knot_placement::scipy;
      const auto g =
          splinekit::detail::interpolate_checked<T>(u, pts, dim, o, interpolation_solver::generic);
      expect_as_accurate<T>(cp, g.control_points(), u, pts, dim, o);
      // Exact ends: the first and last control points are the first and last points.
      for (std::size_t c = 0; c < dim; ++c) {
        EXPECT_EQ(cp[c], pts[c]);
        EXPECT_EQ(cp[(n - 1) * dim + c], pts[(n - 1) * dim + c]);
      }
      expect_interpolates<T>(splinekit::bspline<T>(scipy, cp, dim), u, pts);
    }
}

TYPED_TEST(interpolate_fast_test, end_derivative_path_equals_the_generic_path) {
  // One derivative condition of order 1 or 2 at each end (SciPy's 'clamped' and 'natural'),
  // every datum a knot: a tridiagonal system solved like the not-a-knot one (tolerances as
  // there), and the end conditions hold.
  using T = TypeParam;
  for (const std::size_t dim : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}})
    for (const std::size_t n : {std::size_t{6}, std::size_t{7}, std::size_t{8}, std::size_t{65},
                                std::size_t{66}, std::size_t{2000}})
      for (const int o0 : {1, 2})
        for (const int o1 : {1, 2}) {
          SCOPED_TRACE(::testing::Message()
                       << "dim " << dim << " n " << n << " orders " << o0 << " " << o1);
          const auto pts = random_points<T>(n, dim, static_cast<unsigned>(n * 13 + dim));
          const auto u =
              splinekit::curve_parameters<T>(pts, dim, splinekit::parameterization::chord_length);
          splinekit::interpolation_options<T> o;
          o.placement = knot_placement::scipy;
          std::vector<T> v0(dim), v1(dim);
          for (std::size_t c = 0; c < dim; ++c) {
            v0[c] = T(0.5) - T(c);
            v1[c] = T(c) * T(0.25);
          }
          o.start = {{o0, v0}};
          o.end = {{o1, v1}};
          const auto knots = splinekit::interpolation_knots<T>(u, 3, knot_placement::scipy, 1, 1);
          ASSERT_TRUE(splinekit::detail::is_augmented_cubic<T>(knots, u));
          std::vector<T> cp;
          ASSERT_TRUE(
              splinekit::detail::interpolate_cubic_ends<T>(knots, u, pts, dim, o0, v0, o1, v1, cp));
          const auto g = splinekit::detail::interpolate_checked<T>(u, pts, dim, o,
                                                                   interpolation_solver::generic);
          expect_as_accurate<T>(cp, g.control_points(), u, pts, dim, o);
          const auto s = splinekit::interpolate_curve<T>(
              pts, dim, splinekit::parameterization::chord_length, o);
          expect_as_accurate<T>(s.control_points(), g.control_points(), u, pts, dim, o);
          EXPECT_EQ(s.knots(), g.knots());
          expect_interpolates<T>(s, u, pts);
          // The end conditions, relative to the size of that derivative of the generic result.
          std::vector<T> ds(3 * dim), dg(3 * dim);
          for (const T at : {T(0), T(1)}) {
            const int ord = at == T(0) ? o0 : o1;
            const auto& want = at == T(0) ? v0 : v1;
            s.derivatives(at, 2, ds);
            g.derivatives(at, 2, dg);
            for (std::size_t c = 0; c < dim; ++c) {
              const std::size_t k = static_cast<std::size_t>(ord) * dim + c;
              T scale(1);
              for (std::size_t j = 0; j < dim; ++j)
                scale = std::max(scale, std::abs(dg[static_cast<std::size_t>(ord) * dim + j]));
              // The derivative sums control points times 1/h^ord: rounding grows like the sum.
              T big(0);
              for (const T q : g.control_points()) big = std::max(big, std::abs(q));
              const T h = u[1] - u[0] < u[n - 1] - u[n - 2] ? u[1] - u[0] : u[n - 1] - u[n - 2];
              T amp = big / (ord == 1 ? h : h * h);
              EXPECT_NEAR(ds[k], want[c],
                          256 * std::numeric_limits<T>::epsilon() * std::max(scale, amp));
            }
          }
        }
}

TEST(interpolate_fast, other_end_conditions_take_the_generic_path) {
  // Two conditions at one end: no tridiagonal structure; the cubic fast paths must not
  // claim it. It goes to the elimination without pivoting of any degree
  // (detail/interpolate.hpp: the same bits), which agrees with the pivoting solver to
  // rounding (both backward stable on a well-conditioned system: 64 ulp of the largest
  // control point; observed a few).
  const auto pts = random_points<double>(50, 2, 5);
  const auto u =
      splinekit::curve_parameters<double>(pts, 2, splinekit::parameterization::chord_length);
  splinekit::interpolation_options<double> o;
  o.placement = knot_placement::averaging;
  o.start = {{1, {0.0, 1.0}}, {2, {0.0, 0.0}}};
  const auto s =
      splinekit::interpolate_curve<double>(pts, 2, splinekit::parameterization::chord_length, o);
  {
    auto knots = splinekit::interpolation_knots<double>(u, 3, o.placement, 2, 0);
    std::vector<double> cp;
    ASSERT_TRUE(splinekit::detail::interpolate_unpivoted_any(
        knots, std::span<const double>(u), std::span<const double>(pts), 2, o.start, o.end, cp));
    const auto e = splinekit::detail::interpolant_with_ends(std::move(knots), std::move(cp),
                                                            std::span<const double>(u),
                                                            std::span<const double>(pts), 2);
    const auto a = s.control_points(), b = e.control_points();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "i = " << i;
  }
  const auto g =
      splinekit::detail::interpolate_checked<double>(u, pts, 2, o, interpolation_solver::generic);
  const auto a = s.control_points(), b = g.control_points();
  ASSERT_EQ(a.size(), b.size());
  double scale = 0;
  for (const double v : b) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i], 64 * std::numeric_limits<double>::epsilon() * scale) << "i = " << i;
  // Order 3 at the ends: left to the generic path as well.
  o.placement = knot_placement::scipy;
  o.start = {{3, {0.0, 1.0}}};
  o.end = {{3, {1.0, 0.0}}};
  std::vector<double> cp;
  const auto k = splinekit::interpolation_knots<double>(u, 3, knot_placement::scipy, 1, 1);
  EXPECT_FALSE(splinekit::detail::interpolate_cubic_ends<double>(k, u, pts, 2, 3, o.start[0].value,
                                                                 3, o.end[0].value, cp));
}

TEST(interpolate_fast, not_a_knot_reproduces_cubics) {
  // A cubic polynomial is its own not-a-knot interpolant, on any knots.
  const std::size_t n = 50;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = static_cast<double>(i) / static_cast<double>(n - 1);
    x[i] = v * v;  // uneven spacing
    y[i] = 1 - 2 * x[i] + 3 * x[i] * x[i] * x[i];
  }
  const auto s = splinekit::interpolate<double>(x, y, 1, {.placement = knot_placement::scipy});
  for (double v = 0; v <= 1; v += 1.0 / 256)
    EXPECT_NEAR(s(v)[0], 1 - 2 * v + 3 * v * v * v, 1e-14) << "v = " << v;
}

TEST(interpolate_fast, not_a_knot_on_an_uneven_mesh) {
  // Steps from 1e-9 to 1 side by side: the collocation matrix is totally positive whatever
  // the mesh, so the elimination without pivoting still interpolates to rounding.
  std::vector<double> x{0}, y;
  for (std::size_t i = 1; i < 40; ++i)
    x.push_back(x.back() + (i % 7 == 3 ? 1.0 : 1e-9 * static_cast<double>(i)));
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(std::sin(3.0 * static_cast<double>(i)));
  splinekit::interpolation_options<double> o;
  o.placement = knot_placement::scipy;
  const auto s = splinekit::interpolate<double>(x, y, 1, o);
  const auto g =
      splinekit::detail::interpolate_checked<double>(x, y, 1, o, interpolation_solver::generic);
  expect_interpolates<double>(s, x, y);
  expect_interpolates<double>(g, x, y);
}

TYPED_TEST(interpolate_fast_test, span_walk_equals_find_span) {
  using T = TypeParam;
  const std::vector<T> x{0, T(0.1), T(0.25), T(0.3), T(0.5), T(0.55), T(0.8), T(0.9), 1};
  const auto knots = splinekit::interpolation_knots<T>(x, 3, knot_placement::scipy);
  // Every knot, its neighbours on both sides, and points between them, in increasing order.
  std::vector<T> u;
  for (const T k : knots.values()) {
    u.push_back(std::nextafter(k, T(-1)));
    u.push_back(k);
    u.push_back(std::nextafter(k, T(2)));
  }
  for (T v = 0; v <= 1; v += T(1) / 64) u.push_back(v);
  std::sort(u.begin(), u.end());
  splinekit::detail::span_walker<T> walk(knots);
  for (const T v : u) EXPECT_EQ(walk.next(v), knots.find_span(v)) << "u = " << v;
}

TEST(interpolate_fast, gives_the_generic_error_for_a_singular_system) {
  // Given knots that break Schoenberg-Whitney: four of the six abscissas lie in one span.
  const std::vector<double> x{0, 0.1, 0.2, 0.3, 0.4, 1}, y{1, 2, 3, 4, 5, 6};
  splinekit::interpolation_options<double> o;
  o.placement = knot_placement::given;
  o.knots = {0, 0, 0, 0, 0.8, 0.9, 1, 1, 1, 1};
  std::string fast, generic;
  try {
    (void)splinekit::interpolate<double>(x, y, 1, o);
  } catch (const splinekit::numerical_error& e) {
    fast = e.what();
  }
  try {
    (void)splinekit::detail::interpolate_checked<double>(x, y, 1, o, interpolation_solver::generic);
  } catch (const splinekit::numerical_error& e) {
    generic = e.what();
  }
  EXPECT_THAT(generic, ::testing::HasSubstr("B-spline interpolation: pivot"));
  EXPECT_EQ(fast, generic);
}

TEST(interpolate_fast, declines_a_matrix_wider_than_its_window) {
  // Knots crowded to the left put x_1 = 0.01 in span 5, so row 1 reaches column 5 (ku = 4):
  // wider than the fast path's window, which must decline and leave it to the generic path.
  const std::vector<double> x{0, 0.01, 0.02, 0.03, 0.5, 1};
  const std::vector<double> y{1, 2, 3, 4, 5, 6};
  const splinekit::knot_vector<double> k({0, 0, 0, 0, 0.001, 0.002, 1, 1, 1, 1}, 3);
  std::vector<double> cp;
  EXPECT_FALSE(splinekit::detail::interpolate_cubic_values<double>(k, x, y, 1, cp));
  EXPECT_FALSE((splinekit::detail::interpolate_cubic_banded<double, 1>(k, x, y, cp)));
}

}  // namespace
