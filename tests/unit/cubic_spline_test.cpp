// SPDX-License-Identifier: MIT
// cubic_spline: hand-derived cases exactly (rational), SciPy's short-data rules, the
// reproduction guarantees, multi-column independence, parametric curves, every error message.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/rational.hpp>
#include <utility>
#include <vector>

namespace {

using splinekit::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using end = splinekit::cubic_end<rational>;

std::vector<rational> q(std::initializer_list<long long> v) {
  std::vector<rational> out;
  for (long long e : v) out.emplace_back(e);
  return out;
}
rational d(const splinekit::ppoly<rational>& s, const rational& t, int k, std::size_t c = 0) {
  return s.derivative(t, k)[c];
}

TEST(cubic_spline, natural_three_points_by_hand) {
  // x = 0, 1, 2; y = 0, 1, 0; natural: M0 = M2 = 0, M0 + 4 M1 + M2 = 6 (-1 - 1) => M1 = -3;
  // s'(0) = (y1 - y0) - (2 M0 + M1) / 6 = 3/2.
  const auto s = splinekit::natural_cubic_spline<rational>(q({0, 1, 2}), q({0, 1, 0}));
  EXPECT_EQ(d(s, rational(1), 2), rational(-3));
  EXPECT_EQ(d(s, rational(0), 1), rational(3, 2));
  EXPECT_EQ(d(s, rational(0), 2), rational(0));
  EXPECT_EQ(d(s, rational(2), 2), rational(0));
  EXPECT_EQ(s(rational(1, 2))[0], rational(11, 16));  // 3/2 u - 1/2 u^3 at u = 1/2
}

TEST(cubic_spline, short_data_follows_scipy) {
  // 3 points, not-a-knot at both ends: the parabola through them (y = x^2 here).
  const auto p = splinekit::cubic_spline<rational>(q({0, 1, 3}), q({0, 1, 9}));
  EXPECT_EQ(p(rational(2))[0], rational(4));
  EXPECT_EQ(d(p, rational(5, 2), 3), rational(0));
  // 2 points: not-a-knot gives the line; periodic the constant.
  const auto l = splinekit::cubic_spline<rational>(q({1, 3}), q({2, 6}));
  EXPECT_EQ(l(rational(2))[0], rational(4));
  EXPECT_EQ(d(l, rational(2), 2), rational(0));
  const auto c =
      splinekit::cubic_spline<rational>(q({1, 3}), q({5, 5}), 1, end::periodic(), end::periodic());
  EXPECT_EQ(c(rational(2))[0], rational(5));
}

TEST(cubic_spline, reproduces_cubic_data_exactly) {
  // y = x^3 - 2x^2 + x/3 - 1 on non-uniform x.
  const auto f = [](const rational& x) { return x * x * x - 2 * x * x + x / 3 - 1; };
  const auto f1 = [](const rational& x) { return 3 * x * x - 4 * x + rational(1, 3); };
  const auto f2 = [](const rational& x) { return 6 * x - 4; };
  const std::vector<rational> x{rational(-1),   rational(1, 3), rational(1),
                                rational(5, 2), rational(4),    rational(9, 2)};
  std::vector<rational> y;
  for (const auto& v : x) y.push_back(f(v));
  const std::vector<splinekit::ppoly<rational>> splines{
      splinekit::cubic_spline<rational>(x, y),
      splinekit::cubic_spline<rational>(x, y, 1, end::first_derivative({f1(x.front())}),
                                        end::first_derivative({f1(x.back())})),
      splinekit::cubic_spline<rational>(x, y, 1, end::second_derivative({f2(x.front())}),
                                        end::first_derivative({f1(x.back())})),
      splinekit::cubic_spline<rational>(x, y, 1, end::not_a_knot(),
                                        end::second_derivative({f2(x.back())}))};
  for (const auto& s : splines)
    for (rational t(-1); t <= rational(9, 2); t += rational(1, 7)) EXPECT_EQ(s(t)[0], f(t)) << t;
}

TEST(cubic_spline, natural_reproduces_linear_data_exactly) {
  const auto s = splinekit::natural_cubic_spline<rational>(
      std::vector<rational>{rational(0), rational(1, 2), rational(2), rational(13, 4)},
      std::vector<rational>{rational(-1), rational(1, 2), rational(5), rational(35, 4)});
  for (rational t(0); t <= rational(13, 4); t += rational(1, 8)) EXPECT_EQ(s(t)[0], 3 * t - 1);
}

TEST(cubic_spline, end_values_are_met_exactly) {
  const auto x = q({0, 1, 3, 4, 7}), y = q({1, -2, 0, 5, 1});
  const auto s = splinekit::cubic_spline<rational>(x, y, 1, end::first_derivative({rational(2)}),
                                                   end::second_derivative({rational(-3)}));
  EXPECT_EQ(d(s, rational(0), 1), rational(2));
  EXPECT_EQ(d(s, rational(7), 2), rational(-3));
  const auto z =
      splinekit::cubic_spline<rational>(x, y, 1, end::first_derivative(), end::second_derivative());
  EXPECT_EQ(d(z, rational(0), 1), rational(0));  // empty value: zero
  EXPECT_EQ(d(z, rational(7), 2), rational(0));
}

TEST(cubic_spline, periodic_closes_with_c2_exactly) {
  for (std::size_t n : {3u, 4u, 6u}) {  // 3 points: the 2x2 cyclic shortcut
    std::vector<rational> x, y;
    for (std::size_t i = 0; i < n; ++i) {
      x.push_back(rational(static_cast<long long>(i * i + i)));
      y.push_back(rational(static_cast<long long>((i * 7) % 5)));
    }
    y.back() = y.front();
    const auto s = splinekit::cubic_spline<rational>(x, y, 1, end::periodic(), end::periodic());
    for (int k = 1; k <= 2; ++k) EXPECT_EQ(d(s, x.front(), k), d(s, x.back(), k)) << n << k;
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(s(x[i])[0], y[i]);
  }
}

TEST(cubic_spline, columns_are_independent) {
  const std::vector<double> x{0, 0.3, 1.1, 1.7, 3.0, 3.2};
  const std::vector<double> a{1, 2, 0, -1, 4, 1}, b{0, 0.5, 0.25, 3, 2, 0};
  std::vector<double> ab;
  for (std::size_t i = 0; i < x.size(); ++i) ab.insert(ab.end(), {a[i], b[i]});
  using e = splinekit::cubic_end<double>;
  const auto two =
      splinekit::cubic_spline<double>(x, ab, 2, e::first_derivative({1, -2}), e::not_a_knot());
  const auto sa =
      splinekit::cubic_spline<double>(x, a, 1, e::first_derivative({1}), e::not_a_knot());
  const auto sb =
      splinekit::cubic_spline<double>(x, b, 1, e::first_derivative({-2}), e::not_a_knot());
  for (double t = 0; t <= 3.2; t += 0.05) {
    // The same operations in the same order on each column: bit-identical results.
    EXPECT_EQ(two(t)[0], sa(t)[0]);
    EXPECT_EQ(two(t)[1], sb(t)[0]);
  }
}

TEST(cubic_spline, curve_parameters) {
  const std::vector<std::array<double, 2>> p{{0, 0}, {3, 4}, {3, 5}, {7, 8}};
  using e = splinekit::cubic_end<double>;
  // one normalization (curve_parameters): the parameters run over [0, 1]
  const auto u = splinekit::cubic_spline_curve(p, splinekit::parameterization::uniform);
  EXPECT_EQ(u.breakpoints()[1], 1.0 / 3);
  EXPECT_EQ(u.breakpoints()[3], 1.0);
  const auto c = splinekit::cubic_spline_curve(p, splinekit::parameterization::chord_length,
                                               e::natural(), e::natural());
  EXPECT_DOUBLE_EQ(c.breakpoints()[1], 5.0 / 11);  // chords 5, 1, 5
  EXPECT_EQ(c.breakpoints()[3], 1.0);
  const auto r = splinekit::cubic_spline_curve(p, splinekit::parameterization::centripetal);
  EXPECT_DOUBLE_EQ(r.breakpoints()[1], std::sqrt(5.0) / (2 * std::sqrt(5.0) + 1));
  EXPECT_EQ(r.breakpoints()[3], 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto v = c(c.breakpoints()[i]);
    EXPECT_NEAR(v[0], p[i][0], 1e-14 * 8);  // a few ulps of the largest coordinate
    EXPECT_NEAR(v[1], p[i][1], 1e-14 * 8);
  }
  // a closed loop: periodic ends on a curve whose last point repeats the first
  const std::vector<rational> sq = q({0, 0, 1, 0, 1, 1, 0, 1, 0, 0});
  const auto loop = splinekit::cubic_spline_curve<rational>(
      sq, 2, splinekit::parameterization::uniform, end::periodic(), end::periodic());
  EXPECT_EQ(loop.derivative(rational(0)), loop.derivative(rational(1)));
  EXPECT_EQ(loop(rational(1, 2)), q({1, 1}));
}

TEST(cubic_spline, errors) {
  using e = splinekit::cubic_end<double>;
  const auto build = [](std::vector<double> x, std::vector<double> y, std::size_t cols = 1,
                        e lo = {}, e hi = {}) {
    return [=] { (void)splinekit::cubic_spline<double>(x, y, cols, lo, hi); };
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(build({0, 2, 1}, {0, 0, 0}), ThrowsMessage<splinekit::invalid_input>(
                                               HasSubstr("x[1] = 2 and x[2] = 1 (unsorted)")));
  EXPECT_THAT(build({0, 1, 1}, {0, 0, 0}), ThrowsMessage<splinekit::invalid_input>(
                                               HasSubstr("x[1] = 1 and x[2] = 1 (duplicate)")));
  EXPECT_THAT(build({0, nan, 1}, {0, 0, 0}),
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("x[1] = nan is not finite")));
  EXPECT_THAT(build({0, 1, 2}, {0, 0, 0, 1, nan, 2}, 2),
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("y[2][0] = nan is not finite")));
  EXPECT_THAT(build({0}, {0}),
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("needs at least 2 points, got 1")));
  EXPECT_THAT(build({0, 1, 2}, {0, 1}), ThrowsMessage<splinekit::invalid_input>(HasSubstr(
                                            "y has 2 values, but 3 points of 1 columns need 3")));
  EXPECT_THAT(build({0, 1, 2}, {0, 1, 2}, 0),
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("columns = 0")));
  EXPECT_THAT(build({0, 1, 2}, {0, 1, 0.5}, 1, e::periodic(), e::periodic()),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("first and last values equal, but y[0][0] = 0 and y[2][0] = 0.5")));
  EXPECT_THAT(build({0, 1, 2}, {0, 1, 0}, 1, e::periodic(), e::natural()),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("periodic end condition must be given at both ends")));
  EXPECT_THAT(build({0, 1, 2}, {0, 1, 0}, 1, e::first_derivative({1, 2})),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("left end condition has 2 values, but y has 1 columns")));
  EXPECT_THAT(
      build({0, 1, 2}, {0, 1, 0}, 1, {}, e::second_derivative({nan})),
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("right end value[0] = nan is not finite")));
  EXPECT_THAT(build({0, 1, 2}, {0, 1, 0}, 1, {splinekit::cubic_end_kind::natural, {1}}),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("only first_derivative and second_derivative take one")));
}

TEST(cubic_spline, curve_errors) {
  const std::vector<double> p{0, 0, 1, 1, 1, 1, 2, 0};
  EXPECT_THAT(
      [&] {
        (void)splinekit::cubic_spline_curve<double>(p, 2,
                                                    splinekit::parameterization::chord_length);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("points[1] and points[2] are equal")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::cubic_spline_curve<double>(p, 2, splinekit::parameterization::centripetal);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("points[1] and points[2] are equal")));
  // uniform parameters do not divide by chords: a repeated point is allowed there
  EXPECT_NO_THROW(
      (void)splinekit::cubic_spline_curve<double>(p, 2, splinekit::parameterization::uniform));
  EXPECT_THAT(
      [&] {
        (void)splinekit::cubic_spline_curve<double>(std::vector<double>{0, 1, 2}, 2,
                                                    splinekit::parameterization::uniform);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("not a multiple of dim = 2")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::cubic_spline_curve<double>(std::vector<double>{0, 1}, 2,
                                                    splinekit::parameterization::uniform);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("at least 2 points, got 1")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::cubic_spline_curve<rational>(q({0, 0, 1, 1}), 2,
                                                      splinekit::parameterization::chord_length);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("need square roots")));
}

}  // namespace
