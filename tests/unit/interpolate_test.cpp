// SPDX-License-Identifier: MIT
// B-spline interpolation: exact rational interpolation, knot placements, curves, errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <splinekit/interpolate.hpp>
#include <splinekit/rational.hpp>
#include <vector>

using splinekit::rational;
using ::testing::HasSubstr;

TEST(interpolate, exact_in_rational_with_end_derivatives) {
  const std::vector<rational> x{0, 1, rational(5, 2), 3, 4}, y{0, 1, 0, 2, 1};
  for (int p = 1; p <= 4; ++p) {
    splinekit::interpolation_options<rational> o{.degree = p};
    if (p >= 2) o.start.push_back({1, {rational(3)}});
    if (p >= 3) o.end.push_back({1, {rational(-1)}});
    const auto s = splinekit::interpolate<rational>(x, y, 1, o);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(s(x[i])[0], y[i]) << "p = " << p;
    if (p >= 2) {
      EXPECT_EQ(s.derivative(x.front())[0], rational(3));
    }
    if (p >= 3) {
      EXPECT_EQ(s.derivative(x.back())[0], rational(-1));
    }
  }
}

TEST(interpolate, reproduces_polynomials_of_its_degree) {
  // A cubic is in the spline space: interpolation returns it (to rounding: 64 ulp at |y| <= 125).
  std::vector<double> x, y;
  for (int i = 0; i <= 9; ++i) {
    const double t = 0.5 * i + 0.1 * (i % 3);
    x.push_back(t);
    y.push_back(t * t * t - 2 * t);
  }
  for (auto pl : {splinekit::knot_placement::averaging, splinekit::knot_placement::scipy}) {
    const auto s = splinekit::interpolate<double>(x, y, 1, {.degree = 3, .placement = pl});
    for (double t = x.front(); t <= x.back(); t += 0.07)
      EXPECT_NEAR(s(t)[0], t * t * t - 2 * t, 64 * 2.2e-16 * 125);
  }
}

TEST(interpolate, knot_placements) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5, 6};
  EXPECT_EQ(splinekit::interpolation_knots<double>(x, 3, splinekit::knot_placement::scipy).vector(),
            (std::vector<double>{0, 0, 0, 0, 2, 3, 4, 6, 6, 6, 6}));
  EXPECT_EQ(splinekit::interpolation_knots<double>(x, 2, splinekit::knot_placement::scipy).vector(),
            (std::vector<double>{0, 0, 0, 1.5, 2.5, 3.5, 4.5, 6, 6, 6}));
  EXPECT_EQ(splinekit::interpolation_knots<double>(x, 4, splinekit::knot_placement::scipy).vector(),
            (std::vector<double>{0, 0, 0, 0, 0, 2.5, 3.5, 6, 6, 6, 6, 6}));
  EXPECT_EQ(
      splinekit::interpolation_knots<double>(x, 3, splinekit::knot_placement::averaging).vector(),
      (std::vector<double>{0, 0, 0, 0, 2, 3, 4, 6, 6, 6, 6}));
  // With d1 at both ends, SciPy's _augknt: every data point is a knot.
  EXPECT_EQ(
      splinekit::interpolation_knots<double>(x, 3, splinekit::knot_placement::scipy, 1, 1).vector(),
      (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6, 6}));
}

TEST(interpolate, curve_through_points) {
  const std::vector<double> p{0, 0, 1, 2, 3, 2, 4, 0, 6, 1};
  for (auto kind : {splinekit::parameterization::uniform, splinekit::parameterization::chord_length,
                    splinekit::parameterization::centripetal}) {
    const auto u = splinekit::curve_parameters<double>(p, 2, kind);
    const auto c = splinekit::interpolate_curve<double>(p, 2, kind);
    for (std::size_t i = 0; i < 5; ++i) {
      const auto v = c(u[i]);
      EXPECT_NEAR(v[0], p[2 * i], 1e-14 * 6);  // rounding of the solve at |P| <= 6
      EXPECT_NEAR(v[1], p[2 * i + 1], 1e-14 * 6);
    }
  }
}

TEST(interpolate, errors) {
  const std::vector<double> x{0, 1, 2, 3}, y{0, 1, 0, 1};
  try {
    (void)splinekit::interpolate<double>(std::vector<double>{0, 2, 1, 3}, y, 1);
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("x[1] = 2 and x[2] = 1 (unsorted)"));
  }
  try {
    (void)splinekit::interpolate<double>(x, y, 1, {.degree = 4});
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("degree 4 needs at least 5 conditions"));
  }
  try {
    (void)splinekit::interpolate<double>(x, y, 1, {.degree = 3, .start = {{4, {1}}}});
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("start[0].order = 4 must lie in [1, degree = 3]"));
  }
  try {
    (void)splinekit::interpolate<double>(
        x, y, 1, {.degree = 3, .placement = splinekit::knot_placement::scipy, .start = {{1, {1}}}});
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("needs degree - 1 = 2 of them"));
  }
  try {
    (void)splinekit::interpolate<double>(
        x, y, 1,
        {.degree = 1, .placement = splinekit::knot_placement::given, .knots = {0, 0, 1, 3}});
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("give 2 control points, but 4 points and 0 end derivatives need 4"));
  }
  try {  // Schoenberg-Whitney violated: no datum inside (1.2, 3) for the hat function there
    (void)splinekit::interpolate<double>(std::vector<double>{0, 1, 1.1, 3}, y, 1,
                                         {.degree = 1,
                                          .placement = splinekit::knot_placement::given,
                                          .knots = {0, 0, 1.2, 1.8, 3, 3}});
    FAIL();
  } catch (const splinekit::numerical_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("B-spline interpolation: pivot"));
  }
  try {
    (void)splinekit::curve_parameters<double>(std::vector<double>{0, 0, 1, 1, 1, 1}, 2,
                                              splinekit::parameterization::chord_length);
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points[1] and points[2] are equal"));
  }
  EXPECT_THROW((void)splinekit::interpolate<double>(x, std::vector<double>{0, 1, 0}, 1),
               splinekit::invalid_input);
}

namespace {
// Chord (or centripetal) parameters by the scaled formula |d| = m sqrt(sum (d_c / m)^2),
// m = max |d_c|, which neither overflows nor underflows.
std::vector<double> scaled_parameters(const std::vector<double>& p, std::size_t dim,
                                      bool centripetal) {
  const std::size_t n = p.size() / dim;
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    double m = 0, s = 0;
    for (std::size_t c = 0; c < dim; ++c)
      m = std::max(m, std::abs(p[i * dim + c] - p[(i - 1) * dim + c]));
    for (std::size_t c = 0; c < dim; ++c) {
      const double r = (p[i * dim + c] - p[(i - 1) * dim + c]) / m;
      s += r * r;
    }
    const double d = m * std::sqrt(s);
    u[i] = u[i - 1] + (centripetal ? std::sqrt(d) : d);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) u[i] /= u[n - 1];
  u[n - 1] = 1;
  return u;
}
}  // namespace

TEST(interpolate, chord_parameters_agree_with_the_scaled_formula_at_any_scale) {
  // The fast path squares differences directly; far from overflow and underflow it agrees
  // with the scaled formula to rounding, and near them (1e300, 1e-300) curve_parameters takes
  // the scaled path. Every result is finite, strictly increasing, from 0 to 1.
  std::vector<double> base;
  for (int i = 0; i < 600; ++i) base.push_back(std::sin(0.7 * i) + 0.01 * i);
  for (const std::size_t dim : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{5}})
    for (const double scale : {1.0, 1e150, 1e300, 1e-150, 1e-300, 1e-310})
      for (const bool centripetal : {false, true}) {
        SCOPED_TRACE(::testing::Message() << "dim " << dim << " scale " << scale);
        std::vector<double> p(base.begin(), base.begin() + static_cast<long>(dim * 100));
        for (double& v : p) v *= scale;
        const auto u = splinekit::curve_parameters<double>(
            p, dim,
            centripetal ? splinekit::parameterization::centripetal
                        : splinekit::parameterization::chord_length);
        const auto r = scaled_parameters(p, dim, centripetal);
        ASSERT_EQ(u.size(), r.size());
        EXPECT_EQ(u.front(), 0.0);
        EXPECT_EQ(u.back(), 1.0);
        for (std::size_t i = 0; i < u.size(); ++i) {
          EXPECT_NEAR(u[i], r[i], 8 * std::numeric_limits<double>::epsilon()) << "i = " << i;
          if (i > 0) {
            EXPECT_GT(u[i], u[i - 1]) << "i = " << i;
          }
        }
      }
}

TEST(interpolate, chord_parameters_name_bad_points) {
  const auto chord = splinekit::parameterization::chord_length;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {inf, -inf, nan}) {
    std::vector<double> p{0, 0, 1, 1, 2, 0, 3, 1, 4, 0};
    p[7] = bad;
    try {
      (void)splinekit::curve_parameters<double>(p, 2, chord);
      FAIL();
    } catch (const splinekit::invalid_input& e) {
      EXPECT_THAT(e.what(), HasSubstr("points[3][1] = "));
      EXPECT_THAT(e.what(), HasSubstr("is not finite"));
    }
  }
  try {  // equal consecutive points in the middle of a long 3-D sequence
    std::vector<double> p;
    for (int i = 0; i < 300; ++i) p.insert(p.end(), {double(i), std::sin(double(i)), 0.0});
    p[3 * 200] = p[3 * 199];
    p[3 * 200 + 1] = p[3 * 199 + 1];
    (void)splinekit::interpolate_curve<double>(p, 3, chord,
                                               {.placement = splinekit::knot_placement::scipy});
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points[199] and points[200] are equal"));
  }
  {  // far-apart points: the squares overflow, the scaled lengths do not
    const std::vector<double> p{0, 0, 1e200, 0, 1e200, 1e200};
    const auto u = splinekit::curve_parameters<double>(p, 2, chord);
    EXPECT_EQ(u, (std::vector<double>{0, 0.5, 1}));
  }
}
