// SPDX-License-Identifier: MIT
// fit_auto.hpp: the smoothing fit's limits and flags, the tolerance fit, global knot removal
// and the pinned least-squares fit. Properties on seeded random cases; every reached error
// is checked by evaluating the result, not by trusting what the algorithm reports.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <splinekit/fit_auto.hpp>
#include <string>
#include <vector>

namespace {

using splinekit::invalid_input;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct data {
  std::vector<double> x, y;
};

// m noisy samples of a smooth signal on [offset, offset + 10 scale], values times yscale.
data noisy(std::mt19937& g, std::size_t m, double offset = 0, double scale = 1, double yscale = 1) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.02);
  data d;
  for (std::size_t i = 0; i < m; ++i) d.x.push_back(10.0 * (double(i) + 0.3 * u(g)) / double(m));
  for (double& x : d.x) {
    d.y.push_back(yscale * (std::sin(x) + 0.5 * std::cos(2.7 * x) + noise(g)));
    x = offset + scale * x;
  }
  return d;
}

double max_error_at(const splinekit::bspline<double>& s, const std::vector<double>& u,
                    const std::vector<double>& y, std::size_t dim) {
  double worst = 0;
  std::vector<double> v(dim);
  for (std::size_t i = 0; i < u.size(); ++i) {
    s.eval(u[i], std::span<double>(v));
    double e = 0;
    for (std::size_t c = 0; c < dim; ++c) e += (v[c] - y[i * dim + c]) * (v[c] - y[i * dim + c]);
    worst = std::max(worst, std::sqrt(e));
  }
  return worst;
}

// --- bad input -------------------------------------------------------------------------------

TEST(fit_auto, names_bad_smoothing_input) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5}, y{0, 1, 0, 1, 0, 1};
  EXPECT_THAT([&] { (void)splinekit::smoothing_fit(x, y, 1, -1.0); },
              ThrowsMessage<std::exception>(HasSubstr("s = -1 must be finite and >= 0")));
  EXPECT_THAT([&] { (void)splinekit::smoothing_fit(x, y, 1, 1.0, 6); },
              ThrowsMessage<std::exception>(HasSubstr("degree = 6 must be in 1..5")));
  EXPECT_THAT([&] { (void)splinekit::smoothing_fit(x, y, 1, 1.0, 0); },
              ThrowsMessage<std::exception>(HasSubstr("degree = 0 must be in 1..5")));
  const std::vector<double> x3{0, 1, 2}, y3{0, 1, 0};
  EXPECT_THAT(
      [&] { (void)splinekit::smoothing_fit(x3, y3, 1, 1.0, 3); },
      ThrowsMessage<std::exception>(HasSubstr("degree 3 needs at least 4 data points, got 3")));
  const std::vector<double> xd{0, 1, 1, 3, 4, 5};
  EXPECT_THAT([&] { (void)splinekit::smoothing_fit(xd, y, 1, 1.0); },
              ThrowsMessage<std::exception>(HasSubstr("x[2] = 1")));
  const std::vector<double> wn{1, 1, -1, 1, 1, 1}, wz(6, 0.0);
  EXPECT_THAT([&] { (void)splinekit::smoothing_fit(x, y, 1, 1.0, 3, wn); },
              ThrowsMessage<std::exception>(HasSubstr("weights[2] = -1 must be positive")));
  EXPECT_THAT([&] { (void)splinekit::smoothing_fit(x, y, 1, 1.0, 3, wz); },
              ThrowsMessage<std::exception>(HasSubstr("weights[0] = 0 must be positive")));
  EXPECT_THROW((void)splinekit::smoothing_fit(x, y, 1, std::nan("")), invalid_input);
}

TEST(fit_auto, names_bad_tolerances) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5}, y{0, 1, 0, 1, 0, 1e6};
  EXPECT_THAT(
      [&] { (void)splinekit::tolerance_fit(x, y, 1, 0.0); },
      ThrowsMessage<std::exception>(HasSubstr("tolerance = 0 must be positive and finite")));
  EXPECT_THAT(
      [&] { (void)splinekit::tolerance_fit(x, y, 1, -2.0); },
      ThrowsMessage<std::exception>(HasSubstr("tolerance = -2 must be positive and finite")));
  // 1e-12 at magnitude 1e6: 64 eps 1e6 = 1.4e-8 is the floor.
  EXPECT_THAT([&] { (void)splinekit::tolerance_fit(x, y, 1, 1e-12); },
              ThrowsMessage<std::exception>(
                  HasSubstr("tolerance = 1e-12 is below what double precision can reach for data "
                            "of magnitude 1e+06")));
  const auto c = splinekit::bspline<double>(splinekit::knot_vector<double>::clamped(5, 3),
                                            std::vector<double>{0, 1, 2, 1, 0}, 1);
  EXPECT_THAT([&] { (void)splinekit::reduce_knots(c, 0.0); },
              ThrowsMessage<std::exception>(HasSubstr("tolerance = 0 must be positive")));
  EXPECT_THAT([&] { (void)splinekit::reduce_knots(c, 1e-20); },
              ThrowsMessage<std::exception>(HasSubstr("is below what double precision can reach")));
  const std::vector<double> x2{0, 1}, y2{0, 1};
  EXPECT_THAT(
      [&] { (void)splinekit::tolerance_fit(x2, y2, 1, 0.1, 3); },
      ThrowsMessage<std::exception>(HasSubstr("degree 3 needs at least 4 data points, got 2")));
}

// --- the smoothing fit -------------------------------------------------------------------------

TEST(fit_auto, smoothing_extremes_are_the_polynomial_and_the_interpolant) {
  std::mt19937 g(7);
  const auto d = noisy(g, 40);
  // s above the least-squares polynomial's residual: that polynomial (no interior knot).
  const auto poly = splinekit::smoothing_fit(d.x, d.y, 1, 1e6, 3);
  EXPECT_EQ(poly.status, splinekit::smoothing_status::polynomial);
  EXPECT_EQ(poly.spline.knots().size(), 8U);
  const auto lsq = splinekit::fit<double>(d.x, d.y, 1, poly.spline.knots());
  for (std::size_t i = 0; i < 4; ++i)  // the same least-squares problem: to rounding
    EXPECT_NEAR(poly.spline.control_points()[i], lsq.control_points()[i], 1e-12);
  // s = 0: the interpolating spline; residual zero to rounding at |y| ~ 1.5.
  const auto interp = splinekit::smoothing_fit(d.x, d.y, 1, 0.0, 3);
  EXPECT_EQ(interp.status, splinekit::smoothing_status::interpolating);
  EXPECT_LT(max_error_at(interp.spline, d.x, d.y, 1), 1e-12);
}

TEST(fit_auto, a_missed_target_is_flagged_with_the_residual_reached) {
  std::mt19937 g(8);
  const auto d = noisy(g, 60);
  splinekit::smoothing_fit_options o;
  o.max_knots = 10;  // two interior knots: cannot reach s = 1e-4
  const auto r = splinekit::smoothing_fit(d.x, d.y, 1, 1e-4, 3, {}, o);
  EXPECT_EQ(r.status, splinekit::smoothing_status::knot_budget);
  EXPECT_FALSE(r.reached());
  EXPECT_GT(r.residual, 1e-4);
  EXPECT_LE(r.spline.knots().size(), 10U);
}

TEST(fit_auto, smoothing_residual_meets_s_on_random_cases) {
  // Property (independent of SciPy): residual evaluated from the result within 0.001 s of s,
  // and never more knots than the interpolating spline, on 200 seeded cases including
  // offsets and scales. (Fewer knots for a larger s is not a property of FITPACK's strategy:
  // its knot counts are not monotone in s.)
  std::mt19937 g(2026);
  for (int trial = 0; trial < 200; ++trial) {
    const int k = 1 + trial % 5;
    const double offset = trial % 4 == 1 ? 1e6 : 0.0, scale = trial % 4 == 2 ? 1e-3 : 1.0;
    const double yscale = trial % 4 == 3 ? 1e8 : (trial % 7 == 0 ? 1e-8 : 1.0);
    const auto d = noisy(g, 30 + static_cast<std::size_t>(trial % 50), offset, scale, yscale);
    const double s = 0.0004 * yscale * yscale * static_cast<double>(d.x.size());
    SCOPED_TRACE("trial " + std::to_string(trial));
    const auto r = splinekit::smoothing_fit(d.x, d.y, 1, s, k);
    ASSERT_TRUE(r.reached());
    double res = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      const double e = r.spline.value(d.x[i]) - d.y[i];
      res += e * e;
    }
    if (r.status == splinekit::smoothing_status::converged)
      EXPECT_NEAR(res, s, 0.001 * s);
    else
      EXPECT_LE(res, s * (1 + 1e-9));
    EXPECT_LE(r.spline.knots().size(), d.x.size() + static_cast<std::size_t>(k) + 1);
  }
}

TEST(fit_auto, smoothing_fit_in_float) {
  // float: the same algorithm; the residual within FITPACK's 0.001 s (evaluated in double).
  std::vector<float> x, y;
  for (int i = 0; i < 80; ++i) {
    x.push_back(0.125f * float(i));
    y.push_back(std::sin(x.back()) + 0.05f * std::cos(31.0f * float(i)));
  }
  const float s = 80 * 0.05f * 0.05f * 0.5f;
  const auto r = splinekit::smoothing_fit(x, y, 1, s, 3);
  ASSERT_TRUE(r.reached());
  double res = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = double(r.spline.value(x[i])) - double(y[i]);
    res += e * e;
  }
  EXPECT_NEAR(res, s, 0.002 * s);  // 0.001 s plus float rounding of 80 residuals
}

TEST(fit_auto, pinned_ends_with_fewer_data_than_control_points) {
  // 5 data, 7 control points, 2 pinned at each end: 3 free ones, determined by the data
  // (an unconstrained fit with 7 control points could not be made from 5 data).
  const std::vector<double> x{0, 1, 2, 3, 4}, y{0, 1, 0, 1, 0};
  const auto knots =
      splinekit::knot_vector<double>(std::vector<double>{0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, 3);
  splinekit::end_constraints<double> e{{{0.0}, {1.0}}, {{0.0}, {-1.0}}};
  const auto s = splinekit::fit_pinned(x, y, 1, knots, e);
  EXPECT_NEAR(s.derivative(0.0)[0], 1.0, 1e-12);
  EXPECT_NEAR(s.derivative(4.0)[0], -1.0, 1e-12);
  EXPECT_NEAR(s.value(4.0), 0.0, 1e-12);
}

// --- the tolerance fit --------------------------------------------------------------------------

TEST(fit_auto, tolerance_fit_stays_within_tolerance_on_random_cases) {
  std::mt19937 g(15);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 4;
    const double offset = trial % 3 == 1 ? 1e6 : 0.0, yscale = trial % 3 == 2 ? 1e-6 : 1.0;
    const auto d = noisy(g, 80 + static_cast<std::size_t>(trial), offset, 1.0, yscale);
    // Tolerances above the noise (sigma 0.02): a fit, not an interpolation, is possible.
    const double T = (trial % 2 == 0 ? 0.15 : 0.08) * yscale;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const auto r = splinekit::tolerance_fit(d.x, d.y, 1, T, p);
    EXPECT_TRUE(r.reached);
    const double e = max_error_at(r.spline, d.x, d.y, 1);
    EXPECT_LE(e, T);
    EXPECT_NEAR(e, r.max_error, 1e-12 * yscale);  // the reported error is the real one
    EXPECT_LT(r.control_points(), d.x.size());    // data reduction, not interpolation
    // No fewer control points: with one knot less (each removed in turn) the fit misses T.
    const auto& t = r.spline.knots();
    std::vector<double> interior(t.values().begin() + p + 1, t.values().end() - p - 1);
    for (std::size_t j = 0; j < interior.size(); ++j) {
      auto fewer = interior;
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(j));
      std::vector<double> kv(static_cast<std::size_t>(p) + 1, d.x.front());
      kv.insert(kv.end(), fewer.begin(), fewer.end());
      kv.insert(kv.end(), static_cast<std::size_t>(p) + 1, d.x.back());
      try {
        const auto f = splinekit::fit<double>(d.x, d.y, 1, splinekit::knot_vector<double>(kv, p));
        EXPECT_GT(max_error_at(f, d.x, d.y, 1), T) << "knot " << j << " was not needed";
      } catch (const std::exception&) {  // fewer knots that cannot be fitted: needed too
      }
    }
  }
}

TEST(fit_auto, tolerance_below_the_noise_ends_in_interpolation) {
  std::mt19937 g(16);
  const auto d = noisy(g, 90);
  const auto r = splinekit::tolerance_fit(d.x, d.y, 1, 1e-9, 3);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.control_points(), d.x.size());
  EXPECT_LE(max_error_at(r.spline, d.x, d.y, 1), 1e-9);
}

TEST(fit_auto, tolerance_fit_of_a_curve_and_its_budget) {
  std::vector<double> pts;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * M_PI * i / 199.0;
    pts.push_back(std::cos(a) * (1 + 0.2 * std::sin(5 * a)));
    pts.push_back(std::sin(a) * (1 + 0.2 * std::sin(5 * a)));
  }
  const auto r = splinekit::tolerance_fit_curve(pts, 2, 1e-4, 3);
  EXPECT_LE(max_error_at(r.spline, r.u, pts, 2), 1e-4);
  EXPECT_TRUE(r.reached);
  splinekit::tolerance_fit_options o;
  o.max_control_points = 8;
  EXPECT_THAT(
      [&] {
        (void)splinekit::tolerance_fit_curve(pts, 2, 1e-4, 3,
                                             splinekit::parameterization::chord_length, o);
      },
      ThrowsMessage<std::exception>(
          HasSubstr("above tolerance = 1e-04 (budget 8 control points)")));
  o.throw_on_miss = false;
  const auto miss =
      splinekit::tolerance_fit_curve(pts, 2, 1e-4, 3, splinekit::parameterization::chord_length, o);
  EXPECT_FALSE(miss.reached);
  EXPECT_GT(miss.max_error, 1e-4);
  EXPECT_LE(miss.control_points(), 8U);
  EXPECT_NEAR(max_error_at(miss.spline, miss.u, pts, 2), miss.max_error, 1e-14);
}

// --- knot removal ----------------------------------------------------------------------------

TEST(fit_auto, reduce_removes_inserted_knots_and_stays_within_tolerance) {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 1 + trial % 4;
    const std::size_t n = static_cast<std::size_t>(p) + 2 + static_cast<std::size_t>(trial % 5);
    const double offset = trial % 2 ? 1e6 : 0.0;
    std::vector<double> cp;
    for (std::size_t i = 0; i < 2 * n; ++i) cp.push_back(offset + u(g));
    const splinekit::bspline<double> base(splinekit::knot_vector<double>::clamped(n, p), cp, 2);
    // Exactly removable knots: the same curve with 12 more knots.
    std::vector<double> extra;
    for (int i = 0; i < 12; ++i) extra.push_back(0.01 + 0.98 * u(g));
    std::sort(extra.begin(), extra.end());
    const auto fine = base.refine(extra);
    const double T = 1e-9 * (1 + offset);
    const auto r = splinekit::reduce_knots(fine, T);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(r.removed, 12U);
    EXPECT_EQ(r.curve.knots().size(), base.knots().size());
    EXPECT_LE(r.max_error, T);
    // Dense sampling against the bound and the tolerance.
    for (int i = 0; i <= 1000; ++i) {
      const double s = i / 1000.0;
      const auto a = fine(s), b = r.curve(s);
      EXPECT_LE(std::hypot(a[0] - b[0], a[1] - b[1]),
                r.max_error * (1 + 1e-9) + 1e-15 * (1 + offset));
    }
  }
}

TEST(fit_auto, reduce_of_a_noisy_curve_never_exceeds_the_tolerance) {
  std::mt19937 g(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> cp;
  const std::size_t n = 60;
  for (std::size_t i = 0; i < n; ++i) cp.push_back(std::sin(0.2 * double(i)) + 0.001 * u(g));
  const splinekit::bspline<double> c(splinekit::knot_vector<double>::clamped(n, 3), cp, 1);
  for (const double T : {1e-3, 1e-2, 1e-1}) {
    const auto r = splinekit::reduce_knots(c, T);
    EXPECT_GT(r.removed, 0U);
    EXPECT_LE(r.max_error, T);
    double worst = 0;
    for (int i = 0; i <= 20000; ++i) {
      const double s = i / 20000.0;
      worst = std::max(worst, std::abs(c.value(s) - r.curve.value(s)));
    }
    EXPECT_LE(worst, r.max_error * (1 + 1e-12) + 1e-15) << "T = " << T;
  }
}

// --- pinned ends -----------------------------------------------------------------------------

TEST(fit_auto, pinned_ends_hold_to_rounding) {
  std::mt19937 g(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 2 + trial % 4;
    const double offset = trial % 2 ? 1e6 : 0.0;
    const auto d = noisy(g, 50, offset);
    const auto knots = splinekit::fitting_knots(std::span<const double>(d.x), 12, p);
    splinekit::end_constraints<double> e;
    const std::size_t a = 1 + static_cast<std::size_t>(trial % 3),
                      b = 1 + static_cast<std::size_t>((trial / 3) % 3);
    for (std::size_t j = 0; j < a; ++j) e.start.push_back({2.0 + double(j)});
    for (std::size_t j = 0; j < b; ++j) e.end.push_back({-1.0 - 0.5 * double(j)});
    const auto s = splinekit::fit_pinned<double>(d.x, d.y, 1, knots, e);
    SCOPED_TRACE("trial " + std::to_string(trial));
    // d^j/dx^j scales like 1 / (x range)^j; relative 1e-9 of the value pinned (forward
    // substitution through j + 1 control points of size ~ value * range^j / j!).
    for (std::size_t j = 0; j < a; ++j)
      EXPECT_NEAR(s.derivative(d.x.front(), static_cast<int>(j))[0], e.start[j][0],
                  1e-9 * e.start[j][0]);
    for (std::size_t j = 0; j < b; ++j)
      EXPECT_NEAR(s.derivative(d.x.back(), static_cast<int>(j))[0], e.end[j][0],
                  1e-9 * std::abs(e.end[j][0]));
    // With its own end values pinned the unconstrained fit is the answer again.
    const auto free = splinekit::fit<double>(d.x, d.y, 1, knots);
    splinekit::end_constraints<double> own;
    own.start.push_back(free(d.x.front()));
    own.end.push_back(free(d.x.back()));
    own.end.push_back(free.derivative(d.x.back()));
    const auto same = splinekit::fit_pinned<double>(d.x, d.y, 1, knots, own);
    for (std::size_t i = 0; i < free.control_points().size(); ++i)
      EXPECT_NEAR(same.control_points()[i], free.control_points()[i], 1e-8);
  }
  const auto d = noisy(g, 20);
  const auto knots = splinekit::fitting_knots(std::span<const double>(d.x), 6, 3);
  splinekit::end_constraints<double> bad;
  bad.start = {{0}, {0}, {0}, {0}, {0}};
  EXPECT_THAT([&] { (void)splinekit::fit_pinned<double>(d.x, d.y, 1, knots, bad); },
              ThrowsMessage<std::exception>(
                  HasSubstr("start has 5 constraints; degree 3 allows at most 4")));
  bad.start = {{0, 1}};
  EXPECT_THAT([&] { (void)splinekit::fit_pinned<double>(d.x, d.y, 1, knots, bad); },
              ThrowsMessage<std::exception>(HasSubstr("start[0] has 2 values; expected 1")));
}

}  // namespace
