// SPDX-License-Identifier: MIT
// Periodic interpolation, closed curves and periodic least squares (periodic.hpp), and the
// cyclic band solver behind them: closed forms (the periodic cubic spline, the polygon),
// exact rationals, fits that must reproduce a spline of their own space, and the messages
// of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <span>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/detail/banded.hpp>
#include <splinekit/periodic.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

std::vector<double> random_sites(std::mt19937_64& rng, std::size_t n, double x0, double h) {
  std::uniform_real_distribution<double> step(0.3, 1.6);
  std::vector<double> x(n);
  x[0] = x0;
  for (std::size_t i = 1; i < n; ++i) x[i] = x[i - 1] + h * step(rng);
  return x;
}

TEST(periodic, cubic_equals_the_periodic_cubic_spline) {
  // Degree 3 on knots at the data is the classic periodic cubic spline (a ppoly built by
  // another solver, cubic_spline's cyclic tridiagonal one): 1e-13 relative to max |y| = 2.
  std::mt19937_64 rng(1);
  for (int rep = 0; rep < 20; ++rep) {
    const std::size_t n = 4 + static_cast<std::size_t>(rep);
    const auto x = random_sites(rng, n, rep % 2 ? 1e6 : -3.0, 1.0);
    std::uniform_real_distribution<double> val(-2, 2);
    std::vector<double> y(n);
    for (auto& v : y) v = val(rng);
    y.back() = y.front();
    const auto s = sk::interpolate_periodic<double>(x, y, 1, 3);
    const auto c = sk::cubic_spline<double>(x, y, 1, sk::cubic_end<double>::periodic(),
                                            sk::cubic_end<double>::periodic());
    for (int i = 0; i <= 400; ++i) {
      const double u = i == 400 ? x.back() : x.front() + (x.back() - x.front()) * (i / 400.0);
      for (int k = 0; k <= 2; ++k)
        EXPECT_NEAR(s.value(u, k), c.value(u, k), 1e-12 * std::pow(4.0, k))
            << "n = " << n << " u = " << u << " k = " << k;
    }
  }
}

TEST(periodic, degree_one_is_the_closed_polygon) {
  const std::vector<double> x{0, 1, 2.5, 4}, y{1, 3, -1, 1};
  const auto s = sk::interpolate_periodic<double>(x, y, 1, 1);
  EXPECT_DOUBLE_EQ(s.value(0.5), 2.0);
  EXPECT_DOUBLE_EQ(s.value(3.25), 0.0);
  EXPECT_DOUBLE_EQ(s.value(4.5, 0, sk::boundary::periodic), 2.0);
  EXPECT_DOUBLE_EQ(s.value(-0.75, 0, sk::boundary::periodic), 0.0);
}

TEST(periodic, exact_rationals_interpolate_exactly_for_every_degree) {
  using sk::rational;
  const std::vector<rational> x{rational(-1, 2), 0, rational(1, 3), 2, rational(7, 2), 5, 6};
  const std::vector<rational> y{3, 1, rational(-2, 5), 4, 0, rational(9, 7), 3};
  for (int p = 1; p <= 6; ++p) {
    const auto s = sk::interpolate_periodic<rational>(x, y, 1, p);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(s.value(x[i]), y[i]) << p << " " << i;
    // C^{p-1} across the seam, exactly: derivatives at the end equal those at the start.
    for (int k = 0; k < p; ++k) EXPECT_EQ(s.value(x.back(), k), s.value(x.front(), k)) << p << k;
  }
}

TEST(periodic, knots_are_scipys) {
  const std::vector<double> x{0, 1, 3, 4, 6};
  // odd degree: the data, continued around the circle (spacing 1 2 1 2)
  EXPECT_THAT(sk::periodic_interpolation_knots<double>(x, 3).values(),
              ::testing::ElementsAre(-5, -3, -2, 0, 1, 3, 4, 6, 7, 9, 10));
}

TEST(periodic, knots_for_even_degree_are_shifted_back_half_a_step) {
  const std::vector<double> x{0, 1, 3, 4, 6};
  // x_0, x_i - (x_i - x_{i-1}) / 2, x_{n-1}: 0, 0.5, 2, 3.5, 6; spacing 0.5 1.5 1.5 2.5
  EXPECT_THAT(sk::periodic_interpolation_knots<double>(x, 2).values(),
              ::testing::ElementsAre(-4, -2.5, 0, 0.5, 2, 3.5, 6, 6.5, 8));
  EXPECT_THAT(sk::periodic_knots<double>(std::vector<double>{0, 1, 3}, 2).values(),
              ::testing::ElementsAre(-3, -2, 0, 1, 3, 4, 6));
}

TEST(periodic, closed_curves_pass_through_their_points_and_close_smoothly) {
  const std::vector<double> pts{0, 0, 2, 0.5, 3, 2, 1.5, 3.5, -0.5, 2};  // a pentagon
  for (auto kind : {sk::parameterization::uniform, sk::parameterization::chord_length,
                    sk::parameterization::centripetal}) {
    for (int p = 1; p <= 5; ++p) {
      const auto c = sk::interpolate_closed_curve<double>(pts, 2, kind, p);
      EXPECT_EQ(c.domain(), (sk::interval<double>{0, 1}));
      const std::vector<double> closed{0, 0, 2, 0.5, 3, 2, 1.5, 3.5, -0.5, 2, 0, 0};
      const auto u = sk::curve_parameters(std::span<const double>(closed), 2, kind);
      for (std::size_t i = 0; i < 5; ++i)
        for (std::size_t d = 0; d < 2; ++d)
          EXPECT_NEAR(c(u[i])[d], pts[2 * i + d], 1e-13) << p << " point " << i;
      for (int k = 0; k < p; ++k)
        for (std::size_t d = 0; d < 2; ++d)
          EXPECT_NEAR(c.derivative(1.0, k)[d], c.derivative(0.0, k)[d], 1e-11 * std::pow(10.0, k))
              << "degree " << p << " derivative " << k;
    }
  }
}

TEST(periodic, fit_reproduces_a_periodic_spline_of_its_own_space) {
  // Samples of a periodic spline on the fit's own knots: least squares returns it (up to the
  // normal equations' rounding, 1e-11 of max |c| = 3), with weights, wrapped x included.
  std::mt19937_64 rng(5);
  for (int p = 1; p <= 5; ++p) {
    const std::size_t count = 9;
    const sk::interval<double> period{2.0, 9.0};
    std::vector<double> tau(count + 1);
    for (std::size_t j = 0; j <= count; ++j) tau[j] = 2.0 + 7.0 * (static_cast<double>(j) / count);
    tau.back() = 9.0;
    const auto knots = sk::periodic_knots<double>(tau, p);
    std::uniform_real_distribution<double> val(-3, 3), where(-5.0, 16.0), wt(0.5, 2.0);
    std::vector<double> c(count);
    for (auto& v : c) v = val(rng);
    std::vector<double> cp(knots.count());
    for (std::size_t j = 0; j < cp.size(); ++j) cp[j] = c[j % count];
    const sk::bspline<double> truth(knots, cp, 1);
    std::vector<double> x(200), y(200), w(200);
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = where(rng);
      y[i] = truth.value(x[i], 0, sk::boundary::periodic);
      w[i] = wt(rng);
    }
    const auto s = sk::fit_periodic<double>(x, y, 1, tau, p, w);
    for (std::size_t j = 0; j < cp.size(); ++j)
      EXPECT_NEAR(s.control_points()[j], cp[j], 1e-11 * 3) << "p = " << p << " j = " << j;
    // the count form over the same period builds the same breakpoints
    const auto s2 = sk::fit_periodic<double>(x, y, 1, count, p, w, period);
    for (std::size_t j = 0; j < cp.size(); ++j)
      EXPECT_NEAR(s2.control_points()[j], cp[j], 1e-11 * 3) << "p = " << p << " j = " << j;
  }
}

TEST(periodic, closed_curve_fit_of_a_circle_converges_at_fourth_order) {
  // 400 points on the unit circle, 12 and 24 cubic spans: the radius error is below the
  // interpolation bound 5/384 h^4 max|f| = 9.7e-4 (h = 2 pi / 12, |f| = 1), and halving
  // h divides it by about 2^4 = 16 (between 12 and 20: least squares is near-best in the
  // spline space, whose approximation order is 4).
  std::vector<double> pts;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * M_PI * i / 400.0;
    pts.push_back(std::cos(a));
    pts.push_back(std::sin(a));
  }
  double err[2] = {0, 0};
  for (int j = 0; j < 2; ++j) {
    const auto c = sk::fit_closed_curve<double>(pts, 2, j == 0 ? 12 : 24, 3);
    for (int i = 0; i <= 1000; ++i) {
      const auto q = c(i / 1000.0);
      err[j] = std::max(err[j], std::abs(std::hypot(q[0], q[1]) - 1.0));
    }
    EXPECT_NEAR(c.derivative(1.0, 2)[0], c.derivative(0.0, 2)[0], 1e-9);  // C2 at the seam
  }
  EXPECT_LT(err[0], 9.7e-4);
  EXPECT_GT(err[0] / err[1], 12.0);
  EXPECT_LT(err[0] / err[1], 20.0);
}

TEST(periodic, cyclic_band_solve_matches_the_dense_solve) {
  // Random cyclic band systems with a known solution, n from 1 to 40 (the dense path for
  // small n, where offsets wrap onto each other and add, and the bordered path): residual-
  // free reconstruction to 1e-10 (well-conditioned: diagonal weight 2 over the band).
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> val(-1, 1);
  for (std::size_t n = 1; n <= 40; ++n)
    for (std::size_t lo = 0; lo <= 3; ++lo)
      for (std::size_t hi = 0; hi <= 3; ++hi) {
        sk::detail::cyclic_band<double> a(n, lo, hi);
        const auto l = static_cast<std::ptrdiff_t>(lo), h = static_cast<std::ptrdiff_t>(hi);
        for (std::size_t i = 0; i < n; ++i)
          for (std::ptrdiff_t d = -l; d <= h; ++d)
            a.at(i, d) = val(rng) + (d == 0 ? 2.0 * static_cast<double>(lo + hi + 1) : 0.0);
        std::vector<double> x(2 * n), b(2 * n, 0.0);
        for (auto& v : x) v = val(rng);
        for (std::size_t i = 0; i < n; ++i)
          for (std::ptrdiff_t d = -l; d <= h; ++d)
            for (std::size_t c = 0; c < 2; ++c)
              b[i * 2 + c] += a.at(i, d) * x[a.column(i, d) * 2 + c];
        sk::detail::cyclic_band_solve(a, std::span<double>(b), 2, "test");
        for (std::size_t i = 0; i < 2 * n; ++i)
          ASSERT_NEAR(b[i], x[i], 1e-10) << "n = " << n << " lower " << lo << " upper " << hi;
      }
}

TEST(periodic, bad_input_is_named) {
  const std::vector<double> x{0, 1, 2, 3}, y{1, 2, 0, 1.5};
  EXPECT_THROW((void)sk::interpolate_periodic<double>(x, y, 1, 3), sk::invalid_input);
  EXPECT_THAT([&] { (void)sk::interpolate_periodic<double>(x, y, 1, 3); },
              ThrowsMessage<std::exception>(HasSubstr("y[0][0] = 1 and y[3][0] = 1.5")));
  const std::vector<double> y4{1, 2, 0, 1};
  EXPECT_THAT([&] { (void)sk::interpolate_periodic<double>(x, y4, 1, 5); },
              ThrowsMessage<std::exception>(HasSubstr("degree 5 needs at least 6 points")));
  EXPECT_THAT([&] { (void)sk::interpolate_periodic<double>(x, y4, 1, 0); },
              ThrowsMessage<std::exception>(HasSubstr("degree = 0 must be >= 1")));
  const std::vector<double> xd{0, 1, 1, 3};
  EXPECT_THAT([&] { (void)sk::interpolate_periodic<double>(xd, y4, 1, 2); },
              ThrowsMessage<std::exception>(HasSubstr("(duplicate)")));
  // SciPy's np.allclose tolerance: 1e-15 absolute plus 1e-5 relative is accepted
  const std::vector<double> yc{1, 2, 0, 1 + 1e-7};
  EXPECT_NO_THROW((void)sk::interpolate_periodic<double>(x, yc, 1, 3));
  const std::vector<double> loop{0, 0, 1, 0, 1, 1, 0, 0};
  EXPECT_THAT([&] { (void)sk::interpolate_closed_curve<double>(loop, 2); },
              ThrowsMessage<std::exception>(HasSubstr("points[0] and points[3] are equal")));
  const std::vector<double> two{0, 0, 1, 0};
  EXPECT_THAT(
      [&] { (void)sk::interpolate_closed_curve<double>(two, 2, sk::parameterization::uniform, 3); },
      ThrowsMessage<std::exception>(HasSubstr("at least 3 are needed")));
  const std::vector<double> fx{0, 0.5, 1, 1.5}, fy{0, 1, 0, 1}, w{1, -1, 1, 1};
  EXPECT_THAT([&] { (void)sk::fit_periodic<double>(fx, fy, 1, 2, 3, w); },
              ThrowsMessage<std::exception>(HasSubstr("weights[1] = -1 must be >= 0")));
  // 8 spans but data only in the first half: a basis function sees no datum
  const std::vector<double> hx{0, 0.1, 0.2, 0.3, 4}, hy{0, 1, 0, 1, 0};
  EXPECT_THAT([&] { (void)sk::fit_periodic<double>(hx, hy, 1, 8, 1); },
              ThrowsMessage<std::exception>(HasSubstr("has no datum of positive weight")));
  EXPECT_THAT(
      [&] {
        (void)sk::periodic_knots<double>(std::vector<double>{0, 2, 1}, 3);
      },
      ThrowsMessage<std::exception>(HasSubstr("breakpoints must be strictly increasing")));
}

}  // namespace
