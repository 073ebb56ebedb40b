// SPDX-License-Identifier: MIT
// Cubic smoothing splines: closed forms (linear data, n = 3), the SciPy knot layout, the
// bad-input messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <splinekit/smoothing.hpp>
#include <vector>

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

using vec = std::vector<double>;

TEST(smoothing, linear_data_is_reproduced_for_every_lambda) {
  // A line has no curvature and no residual: the minimiser for every lambda, and its
  // influence matrix has trace n at lambda = 0, tending to 2 (the line) as lambda grows.
  const vec x{-3, -1, 0, 2.5, 4, 7}, y{-5, -1, 1, 6, 9, 15};  // 2x + 1
  for (double lam : {0.0, 1e-6, 1.0, 1e6}) {
    const auto r = splinekit::smoothing_spline(x, y, 1, lam);
    for (double u = -3; u <= 7; u += 0.25)
      EXPECT_NEAR(r.spline(u)[0], 2 * u + 1, 1e-12 * 15) << "lambda " << lam << " u " << u;
    EXPECT_NEAR(r.residual, 0.0, 1e-20);
  }
  EXPECT_GT(splinekit::smoothing_spline(x, y, 1, 1e-9).dof, 5.99);
  EXPECT_LT(splinekit::smoothing_spline(x, y, 1, 1e9).dof, 2.01);
}

TEST(smoothing, three_points_closed_form) {
  // n = 3, x = 0, 1, 2, unit weights: one interior second derivative gamma solves
  // (R + lambda P) gamma = Q^T y with R = 2/3, Q^T = (1, -2, 1), P = 6, so for y = (0, 1, 0):
  // gamma = -2 / (2/3 + 6 lambda); s(1) = 1 - lambda * (-2) * gamma.
  const vec x{0, 1, 2}, y{0, 1, 0};
  const double lam = 0.25;
  const double gamma = -2.0 / (2.0 / 3.0 + 6.0 * lam);
  const auto r = splinekit::smoothing_spline(x, y, 1, lam);
  EXPECT_NEAR(r.spline(1.0)[0], 1.0 + 2.0 * lam * gamma, 1e-15);
  EXPECT_NEAR(r.spline(0.0)[0], -lam * gamma, 1e-15);
  EXPECT_NEAR(r.spline.derivative(1.0, 2)[0], gamma, 1e-14);
  EXPECT_NEAR(r.spline.derivative(0.0, 2)[0], 0.0, 1e-14);  // natural ends
  EXPECT_NEAR(r.spline.derivative(2.0, 2)[0], 0.0, 1e-14);
}

TEST(smoothing, returns_scipys_bspline_layout) {
  const vec x{0, 0.5, 1.5, 2, 3.5}, y{1, 0, 2, 1, 3};
  const auto r = splinekit::smoothing_spline(x, y, 1, 0.1);
  EXPECT_EQ(r.spline.degree(), 3);
  EXPECT_EQ(r.spline.control_points().size(), x.size() + 2);
  const vec t{0, 0, 0, 0, 0.5, 1.5, 2, 3.5, 3.5, 3.5, 3.5};
  ASSERT_EQ(r.spline.knots().size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(r.spline.knots()[i], t[i]);
  EXPECT_EQ(r.lambda, 0.1);
  EXPECT_EQ(r.evaluations, 1);
}

TEST(smoothing, names_bad_weights) {
  const vec x{0, 1, 2, 3}, y{0, 1, 0, 1};
  EXPECT_THAT(
      [&] {
        (void)splinekit::smoothing_spline(x, y, 1, 1.0, vec{1, 2, -1, 1});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[2] = -1 must be positive")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::smoothing_spline_gcv(x, y, 1, vec{0, 0, 0, 0});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[0] = 0 must be positive")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::smoothing_spline(x, y, 1, 1.0, vec{1, 1});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights has 2 values; expected 4")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::smoothing_spline(x, y, 1, 1.0, vec{1, std::nan(""), 1, 1});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[1] = nan is not finite")));
}

TEST(smoothing, names_a_bad_lambda) {
  const vec x{0, 1, 2, 3}, y{0, 1, 0, 1};
  EXPECT_THAT(
      [&] { (void)splinekit::smoothing_spline(x, y, 1, -0.5); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("lambda = -0.5 must be finite and >= 0")));
  EXPECT_THAT(
      [&] { (void)splinekit::smoothing_spline(x, y, 1, std::numeric_limits<double>::infinity()); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("lambda = inf")));
}

TEST(smoothing, names_bad_abscissas_and_sizes) {
  EXPECT_THAT(
      [] {
        (void)splinekit::smoothing_spline(vec{0, 1}, vec{0, 1}, 1, 1.0);
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("smoothing spline needs at least 3 points, got 2")));
  EXPECT_THAT(
      [] {
        (void)splinekit::smoothing_spline(vec{0, 1, 1, 2}, vec{0, 1, 2, 3}, 1, 1.0);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("x[1] = 1 and x[2] = 1 (duplicate)")));
  EXPECT_THAT(
      [] {
        (void)splinekit::smoothing_spline_gcv(vec{0, 2, 1, 3}, vec{0, 1, 2, 3}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("x[1] = 2 and x[2] = 1 (unsorted)")));
  EXPECT_THAT(
      [] {
        (void)splinekit::smoothing_spline(vec{0, 1, 2}, vec{0, 1}, 1, 1.0);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("y has 2 values")));
  EXPECT_THAT(
      [] {
        (void)splinekit::smoothing_spline(vec{0, 1, 2}, vec{0, INFINITY, 1}, 1, 1.0);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("y[1][0] = inf is not finite")));
  EXPECT_THAT(
      [] {
        splinekit::smoothing_options o;
        o.xatol = 0;
        (void)splinekit::smoothing_spline_gcv(vec{0, 1, 2}, vec{0, 1, 1}, 1, {}, o);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("xatol = 0")));
}

TEST(smoothing, gcv_search_skips_lambdas_too_ill_conditioned_for_double) {
  // 2000 points spaced ~1e-5: the system's condition is ~16 lambda / h^3, beyond 1 / eps
  // for lambda above ~1e-3, where s'' carries no correct digit. A given lambda there is
  // solved and its `condition` reported; the GCV search (SciPy's range (0, n) reaches far
  // beyond) scores such lambdas as worse than any usable one and picks a usable lambda.
  vec x, y;
  double t = 0;
  for (int i = 0; i < 2000; ++i) {
    t += 1e-5 * (0.5 + std::fmod(0.618034 * i, 1.0));
    x.push_back(t);
    y.push_back(std::sin(300.0 * t) + 0.2 * std::cos(7.3 * i * i));
  }
  const double unusable = 1 / std::numeric_limits<double>::epsilon();
  EXPECT_GT(splinekit::smoothing_spline(x, y, 1, 1000.0).condition, unusable);
  const auto r = splinekit::smoothing_spline_gcv(x, y, 1);
  EXPECT_TRUE(std::isfinite(r.gcv));
  EXPECT_LE(r.condition, unusable);
  EXPECT_LT(r.lambda, 1e-3);
  // the condition bound grows with lambda
  EXPECT_LT(splinekit::smoothing_spline(x, y, 1, 1e-9).condition,
            splinekit::smoothing_spline(x, y, 1, 1e-6).condition);
}

TEST(smoothing, curve_needs_distinct_consecutive_points) {
  const vec pts{0, 0, 1, 1, 1, 1, 2, 0};  // points 1 and 2 coincide
  EXPECT_THROW((void)splinekit::smoothing_curve(pts, 2, 0.1), splinekit::invalid_input);
}

}  // namespace
