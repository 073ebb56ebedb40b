// SPDX-License-Identifier: MIT
// B-spline interpolation of degree 2..7 by elimination without pivoting
// (detail/interpolate.hpp) against the pivoting banded solver it replaces on well-spaced
// sites (detail/banded.hpp, interpolation_solver::generic): many random cases, 1-3
// dimensions (4: declined, the pivoting solver's bits), SciPy's knots with and without end
// derivatives and averaged knots with derivatives, abscissas far from the origin (1e6) and badly
// scaled (1e-8 .. 1e8); and the hand-over to the pivoting solver where a pivot is tiny or the
// system singular.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <splinekit/interpolate.hpp>
#include <string>
#include <vector>

namespace {

using splinekit::knot_placement;
using splinekit::detail::interpolation_solver;

template <class T>
class interpolate_unpivoted_test : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(interpolate_unpivoted_test, reals);

template <class T>
T max_abs(std::span<const T> v) {
  T m(0);
  for (const T a : v) m = std::max(m, std::abs(a));
  return m;
}

// The two solvers are backward stable on the same system; for sites whose spacing varies by
// at most 3x the collocation matrix's condition number is small (de Boor: bounded by a
// constant of the degree, ~10^2 for degree 7 here, observed differences below 40 ulp of the
// largest control point for double), so they agree to 2^-30 (double; ~1e-9) and 2^-10
// (float; 1e-3) of the largest control point: far above rounding, far below any wrong row.
template <class T>
T tolerance() {
  return std::is_same_v<T, double> ? T(0x1p-30) : T(0x1p-10);
}

TYPED_TEST(interpolate_unpivoted_test, AgreesWithThePivotingSolver) {
  using T = TypeParam;
  std::mt19937 gen(20261222);
  std::uniform_real_distribution<double> step(0.5, 1.5), val(-1.0, 1.0);
  int cases = 0;
  for (int degree = 2; degree <= 7; ++degree)
    for (const std::size_t dim : {1u, 2u, 3u, 4u})
      for (int variant = 0; variant < 3; ++variant)
        for (const double offset : {0.0, 1e6})
          for (const double scale : {1e-8, 1.0, 1e8}) {
            // float: unit scale only (1e6 + 1e-8 spacing is below float's resolution, and a
            // 6th derivative of data scaled by 1e-8 is 1e48, beyond float's range)
            if (std::is_same_v<T, float> && scale != 1.0) continue;
            const std::size_t n =
                static_cast<std::size_t>(degree) + 2 + static_cast<std::size_t>(gen() % 40);
            std::vector<T> x(n), y(n * dim);
            double c = 0;
            for (std::size_t i = 0; i < n; ++i) {
              c += step(gen);
              x[i] = static_cast<T>(offset + scale * c);
            }
            for (auto& v : y) v = static_cast<T>(val(gen));
            splinekit::interpolation_options<T> o;
            o.degree = degree;
            o.placement = variant == 2 ? knot_placement::averaging : knot_placement::scipy;
            // variant 1: SciPy's p - 1 end derivatives (split as SciPy's bc_type does);
            // variant 2: one or two derivatives at each end on averaged knots
            const std::size_t nd = variant == 1   ? static_cast<std::size_t>(degree - 1)
                                   : variant == 2 ? std::min<std::size_t>(2, degree - 1) * 2
                                                  : 0;
            for (std::size_t k = 0; k < nd; ++k) {
              const bool at_start = variant == 1 ? k < nd / 2 + nd % 2 : k % 2 == 0;
              const int order = variant == 1
                                    ? static_cast<int>(at_start ? k + 1 : k - (nd / 2 + nd % 2) + 1)
                                    : static_cast<int>(k / 2 + 1);
              std::vector<T> v(dim);
              for (auto& a : v) a = static_cast<T>(val(gen) / std::pow(scale, order));
              (at_start ? o.start : o.end).push_back({order, v});
            }
            const std::string what = "degree " + std::to_string(degree) + " dim " +
                                     std::to_string(dim) + " variant " + std::to_string(variant) +
                                     " offset " + std::to_string(offset) + " scale " +
                                     std::to_string(scale);
            const std::span<const T> xs(x), ys(y);
            const auto fast = splinekit::interpolate(xs, ys, dim, o);
            const auto slow = splinekit::detail::interpolate_checked(xs, ys, dim, o,
                                                                     interpolation_solver::generic);
            // the unpivoted solver took these systems (not the fallback) in 1 to 3 dimensions;
            // it declines 4 (the pivoting solver's bits)
            std::vector<T> cp;
            const auto knots = splinekit::interpolation_knots(xs, degree, o.placement,
                                                              o.start.size(), o.end.size());
            EXPECT_EQ(splinekit::detail::interpolate_unpivoted_any(knots, xs, ys, dim, o.start,
                                                                   o.end, cp),
                      dim <= 3)
                << what;
            const auto a = fast.control_points(), b = slow.control_points();
            ASSERT_EQ(a.size(), b.size()) << what;
            if (dim > 3 && degree != 3) {
              for (std::size_t i = 0; i < a.size(); ++i)
                ASSERT_EQ(a[i], b[i]) << what << " i " << i;
            }
            const T tol = tolerance<T>() * max_abs(b);
            for (std::size_t i = 0; i < a.size(); ++i)
              ASSERT_NEAR(a[i], b[i], tol) << what << " i " << i;
            // and it interpolates: s(x_i) = y_i to the same relative tolerance of max |y|
            const T ytol = tolerance<T>() * max_abs(ys);
            for (std::size_t i = 0; i < n; ++i) {
              const auto v = fast(x[i]);
              for (std::size_t k = 0; k < dim; ++k)
                ASSERT_NEAR(v[k], y[i * dim + k], ytol) << what << " x[" << i << "]";
            }
            ++cases;
          }
  EXPECT_EQ(cases, (std::is_same_v<T, float> ? 144 : 432));
}

// Sites 1 - 1e-9 and 1 + 1e-9 in the same knot span: two nearly equal rows, a pivot ~1e-9 of
// its row (below the 2^-26 floor), so the pivoting solver takes the system, whose result is
// then the generic path's, bit for bit.
TEST(interpolate_unpivoted, TinyPivotHandsOverToThePivotingSolver) {
  const std::vector<double> x{0.0, 1.0 - 1e-9, 1.0 + 1e-9, 2.0}, y{1.0, 2.0, -1.0, 0.5};
  splinekit::interpolation_options<double> o;
  o.degree = 2;
  o.placement = knot_placement::given;
  o.knots = {0, 0, 0, 1, 2, 2, 2};
  const splinekit::knot_vector<double> knots(o.knots, 2);
  std::vector<double> cp;
  const std::vector<splinekit::end_derivative<double>> none;
  EXPECT_FALSE(splinekit::detail::interpolate_unpivoted_any(
      knots, std::span<const double>(x), std::span<const double>(y), 1, none, none, cp));
  const auto a = splinekit::interpolate(x, y, 1, o);
  const auto b = splinekit::detail::interpolate_checked(
      std::span<const double>(x), std::span<const double>(y), 1, o, interpolation_solver::generic);
  const auto ca = a.control_points(), cb = b.control_points();
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t i = 0; i < ca.size(); ++i) EXPECT_EQ(ca[i], cb[i]) << i;
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(a(x[i])[0], y[i], 1e-5) << i;  // condition ~1e9
}

// Sites violating Schoenberg-Whitney (x_1 = 1 outside the support (0, 0.2) of B_1): the
// unpivoted solver declines (its diagonal lies outside the row) and the pivoting solver
// reports the singular system, as before.
TEST(interpolate_unpivoted, SingularSystemStillReported) {
  const std::vector<double> x{0.0, 1.0, 1.5, 1.8, 2.0}, y{1, 2, 3, 4, 5};
  splinekit::interpolation_options<double> o;
  o.degree = 2;
  o.placement = knot_placement::given;
  o.knots = {0, 0, 0, 0.1, 0.2, 2, 2, 2};
  const splinekit::knot_vector<double> knots(o.knots, 2);
  std::vector<double> cp;
  const std::vector<splinekit::end_derivative<double>> none;
  EXPECT_FALSE(splinekit::detail::interpolate_unpivoted_any(
      knots, std::span<const double>(x), std::span<const double>(y), 1, none, none, cp));
  EXPECT_THROW((void)splinekit::interpolate(x, y, 1, o), splinekit::numerical_error);
}

// Long inputs cross the sweep's blocks of 256 rows: the same control points as the pivoting
// solver on either side of each block boundary.
TEST(interpolate_unpivoted, BlocksOfRows) {
  for (const std::size_t n : {255u, 256u, 257u, 513u, 1000u}) {
    std::mt19937 gen(static_cast<unsigned>(n));
    std::uniform_real_distribution<double> step(0.5, 1.5), val(-1.0, 1.0);
    std::vector<double> x(n), y(n);
    double c = 1e6;
    for (std::size_t i = 0; i < n; ++i) {
      c += step(gen);
      x[i] = c;
      y[i] = val(gen);
    }
    for (const int degree : {4, 5}) {
      splinekit::interpolation_options<double> o;
      o.degree = degree;
      o.placement = knot_placement::scipy;
      const auto a = splinekit::interpolate(x, y, 1, o);
      const auto b = splinekit::detail::interpolate_checked(std::span<const double>(x),
                                                            std::span<const double>(y), 1, o,
                                                            interpolation_solver::generic);
      const auto ca = a.control_points(), cb = b.control_points();
      const double tol = 0x1p-30 * max_abs(cb);
      for (std::size_t i = 0; i < ca.size(); ++i)
        ASSERT_NEAR(ca[i], cb[i], tol) << "n " << n << " degree " << degree << " i " << i;
    }
  }
}

}  // namespace
