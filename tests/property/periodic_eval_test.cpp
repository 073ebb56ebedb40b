// SPDX-License-Identifier: MIT
// boundary::periodic on every form: inside the domain it is the plain evaluation bit for bit,
// hi maps to lo, u + m T gives s(u) to within what the wrap and the rounding of u + m T allow,
// the batch paths agree with the point path, the wrap itself is within a few ulps of the exact
// remainder (checked in exact rationals), and periodic B-splines of degree 1..7 are C^{p-1}
// across the seam. Fixed seeds; failures print the form, the seed or the parameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <string>
#include <vector>

namespace sk = splinekit;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

struct forms {
  // Periodic shapes near the origin and far from it (1e6), and plain ones (wrapping is
  // defined for any form; only the seam is then a jump).
  sk::bspline<double> bs = sk::interpolate_periodic<double>(
      std::vector<double>{1e6, 1e6 + 0.7, 1e6 + 1.5, 1e6 + 2.0, 1e6 + 3.1},
      std::vector<double>{1, 0, 2, -1, 0, 1, 3, 2, 1, 0}, 2, 3);
  sk::nurbs<double> nu = sk::nurbs<double>::circle({1, -1}, 2.0);
  sk::bezier<double> bz{std::vector<double>{0, 0, 1, 3, 3, 3, 4, 0}, 2};
  sk::ppoly<double> pp = sk::cubic_spline<double>(
      std::vector<double>{-3, -1, 0.5, 2}, std::vector<double>{1, -1, 2, 1}, 1,
      sk::cubic_end<double>::periodic(), sk::cubic_end<double>::periodic());
  sk::hermite_spline<double> he =
      sk::catmull_rom(std::vector<double>{0, 0, 1, 2, 3, 1, 5, 2}, 2, {.closed = true});
  sk::uniform_cubic_spline<double> un{0.25,
                                      0.5,
                                      std::vector<double>{0, 1, 0, -1, 0, 2, 0},
                                      1,
                                      sk::cubic_end<double>::periodic(),
                                      sk::cubic_end<double>::periodic()};
};

template <class F>
void for_each_form(const forms& f, F&& fn) {
  fn(f.bs, "bspline");
  fn(f.nu, "nurbs");
  fn(f.bz, "bezier");
  fn(f.pp, "ppoly");
  fn(f.he, "hermite_spline");
  fn(f.un, "uniform_cubic_spline");
}

// max |s^(k)| over a dense sample of the domain, times 2 (between samples it may be larger).
template <class S>
double derivative_bound(const S& s, int k) {
  const auto d = s.domain();
  double m = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double u = d.lo + (d.hi - d.lo) * (i / 2000.0);
    for (double v : s.derivative(u, k)) m = std::max(m, std::abs(v));
  }
  return 2 * m + 1e-300;
}

TEST(periodic_eval, inside_the_domain_is_the_plain_evaluation_bit_for_bit) {
  forms f;
  for_each_form(f, [](const auto& s, const char* name) {
    const auto d = s.domain();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> pick(d.lo, d.hi);
    for (int i = 0; i < 200; ++i) {
      const double u = i == 0 ? d.lo : pick(rng);
      for (int k = 0; k <= 2; ++k)
        EXPECT_EQ(s.derivative(u, k, sk::boundary::periodic), s.derivative(u, k))
            << name << " u = " << u << " k = " << k;
    }
    // hi is lo again: the whole evaluation (every derivative) is the one at lo.
    for (int k = 0; k <= 3; ++k)
      EXPECT_EQ(s.derivative(d.hi, k, sk::boundary::periodic), s.derivative(d.lo, k)) << name;
  });
}

TEST(periodic_eval, shifts_by_whole_periods_give_the_same_values) {
  forms f;
  for_each_form(f, [](const auto& s, const char* name) {
    const auto d = s.domain();
    const double period = d.hi - d.lo, big = std::max(std::abs(d.lo), std::abs(d.hi));
    std::mt19937_64 rng(12);
    // Away from the seam, where the plain forms jump.
    std::uniform_real_distribution<double> pick(d.lo + 0.01 * period, d.hi - 0.01 * period);
    for (int k = 0; k <= 1; ++k) {
      const double slope = derivative_bound(s, k + 1), scale = derivative_bound(s, k);
      for (double m : {-3.0, -1.0, 1.0, 2.0, 7.0, -1000.0, 1e6, -1e6}) {
        for (int i = 0; i < 40; ++i) {
          const double u = pick(rng), um = u + m * period;
          // The tolerance: u + m T is rounded once (half an ulp of um), m T once (half an ulp
          // of |m| T), and the wrap is within 4 ulps of max(|lo|, |hi|) of its exact result;
          // times the slope, plus 8 ulps of the values themselves.
          const double du = (std::abs(um) + std::abs(m) * period + 8 * big) * eps;
          const double tol = slope * du + 8 * eps * scale;
          const auto a = s.derivative(um, k, sk::boundary::periodic), b = s.derivative(u, k);
          for (std::size_t c = 0; c < a.size(); ++c)
            EXPECT_NEAR(a[c], b[c], tol) << name << " k = " << k << " u = " << u << " m = " << m;
        }
      }
    }
  });
}

TEST(periodic_eval, wrap_is_within_a_few_ulps_of_the_exact_remainder) {
  // The exact remainder of each double, computed in rationals, against wrap_periodic.
  std::mt19937_64 rng(13);
  const std::vector<sk::interval<double>> domains{
      {0, 1}, {-2.5, 0.75}, {1e6, 1e6 + 3.1}, {-1e6 - 0.3, -1e6 + 7}, {1e-8, 3e-8}, {-1e8, 2e8}};
  for (const auto& d : domains) {
    const double big = std::max(std::abs(d.lo), std::abs(d.hi));
    const sk::rational lo = sk::rational::from_double(d.lo);
    const sk::rational period = sk::rational::from_double(d.hi - d.lo);  // T as a double
    for (double reach : {1.0, 1e3, 1e9, 1e15}) {
      std::uniform_real_distribution<double> pick(-reach, reach);
      for (int i = 0; i < 200; ++i) {
        const double u = d.lo + pick(rng) * (d.hi - d.lo);
        const double v = sk::detail::wrap_periodic(u, d);
        ASSERT_TRUE(d.lo <= v && v < d.hi) << "u = " << u << " gives " << v;
        const sk::rational exact =
            sk::detail::wrap_periodic(sk::rational::from_double(u), {lo, lo + period});
        const double err = std::abs(static_cast<double>(sk::rational::from_double(v) - exact));
        // Near the seam the exact remainder may lie just below hi while v = lo: judge by the
        // distance around the circle.
        const double around = std::min(err, std::abs(err - (d.hi - d.lo)));
        EXPECT_LE(around, 4 * eps * big)
            << "u = " << u << " domain [" << d.lo << ", " << d.hi << "]";
      }
    }
  }
}

TEST(periodic_eval, a_period_that_overflows_still_wraps_finite_parameters) {
  // hi - lo = inf: u is shifted by the (unrepresentable) period in two finite steps.
  const sk::interval<double> d{-1.5e308, 1.5e308};
  EXPECT_EQ(sk::detail::wrap_periodic(1.7e308, d), -1.5e308 + 0.2e308);
  EXPECT_EQ(sk::detail::wrap_periodic(-1.7e308, d), 1.5e308 - 0.2e308);
  EXPECT_EQ(sk::detail::wrap_periodic(1.5e308, d), -1.5e308);
  EXPECT_EQ(sk::detail::wrap_periodic(0.5, d), 0.5);
  const sk::bezier<double> line{std::vector<double>{0, 1}, 1};  // domain [0, 1]: T finite
  EXPECT_EQ(line.value(1.75, 0, sk::boundary::periodic), 0.75);
  EXPECT_EQ(line.value(-0.25, 0, sk::boundary::periodic), 0.75);
}

TEST(periodic_eval, exact_rationals_wrap_exactly) {
  using sk::rational;
  const std::vector<rational> x{0, 1, 3, 4, 6}, y{1, 2, 0, 5, 1};
  const auto s = sk::interpolate_periodic<rational>(x, y, 1, 3);
  for (const rational& u : {rational(1, 3), rational(5, 2), rational(0), rational(59, 10)})
    for (const long long m : {-7LL, -1LL, 1LL, 2LL, 1000000007LL})
      for (int k = 0; k <= 2; ++k)
        EXPECT_EQ(s.value(u + rational(m) * rational(6), k, sk::boundary::periodic), s.value(u, k))
            << u << " + " << m << " T, k = " << k;
  EXPECT_EQ(s.value(rational(6), 0, sk::boundary::periodic), rational(1));
}

TEST(periodic_eval, batch_paths_agree_with_the_point_path) {
  forms f;
  std::mt19937_64 rng(14);
  for_each_form(f, [&](const auto& s, const char* name) {
    const auto d = s.domain();
    const double period = d.hi - d.lo;
    std::uniform_real_distribution<double> pick(d.lo - 3 * period, d.hi + 3 * period);
    std::vector<double> u(5000);
    for (auto& v : u) v = pick(rng);
    u[0] = d.hi;
    u[1] = d.lo - period;
    std::vector<double> sorted_u = u;
    std::sort(sorted_u.begin(), sorted_u.end());
    const std::size_t dim = s.dim();
    for (const auto* us : {&u, &sorted_u}) {
      for (int k = 0; k <= 1; ++k) {
        std::vector<double> out(us->size() * dim);
        sk::eval_batch(s, *us, out, k, {.policy = sk::boundary::periodic});
        // The batch kernels evaluate B-splines (and NURBS) through span Taylor polynomials:
        // 1e-13 of the derivative's scale (the batch tests' tolerance); the other forms use
        // the same arithmetic as the point path, to a few ulps.
        const double tol = 1e-13 * derivative_bound(s, k);
        for (std::size_t i = 0; i < us->size(); ++i) {
          const auto p = s.derivative((*us)[i], k, sk::boundary::periodic);
          for (std::size_t c = 0; c < dim; ++c)
            ASSERT_NEAR(out[i * dim + c], p[c], tol)
                << name << " k = " << k << " u = " << (*us)[i] << " (index " << i << ")";
        }
      }
    }
    // The span verbs (s.eval(us, out, k, b)) take the policy as well.
    std::vector<double> out(u.size() * dim);
    s.eval(std::span<const double>(u), std::span<double>(out), 0, sk::boundary::periodic);
    for (std::size_t c = 0; c < dim; ++c)
      EXPECT_EQ(out[c], s.derivative(d.lo, 0)[c]) << name << ": u = hi is lo";
  });
}

TEST(periodic_eval, batch_evaluator_grid_over_several_periods) {
  forms f;
  const auto& s = f.bs;
  const auto d = s.domain();
  const double period = d.hi - d.lo;
  sk::batch_evaluator<double> ev(s);
  const std::size_t m = 3001;
  std::vector<double> out(m * 2);
  ev.eval_grid({d.lo - period, d.hi + period}, m, out, {.policy = sk::boundary::periodic});
  for (std::size_t i = 0; i < m; i += 7) {
    const double u = i + 1 == m
                         ? d.hi + period
                         : (d.lo - period) + (3 * period) * (static_cast<double>(i) / (m - 1));
    const auto p = s(u, sk::boundary::periodic);
    for (std::size_t c = 0; c < 2; ++c) EXPECT_NEAR(out[i * 2 + c], p[c], 1e-12) << "u = " << u;
  }
}

TEST(periodic_eval, non_finite_parameters_still_throw) {
  forms f;
  for_each_form(f, [](const auto& s, const char* name) {
    for (double u :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
      EXPECT_THROW((void)s(u, sk::boundary::periodic), sk::out_of_domain) << name;
      std::vector<double> us{0.5, u}, out(2 * s.dim());
      EXPECT_THROW(sk::eval_batch(s, us, out, 0, {.policy = sk::boundary::periodic}),
                   sk::out_of_domain)
          << name;
    }
  });
}

TEST(periodic_eval, periodic_bsplines_are_smooth_across_the_seam) {
  // Degree 1..7 on random data (seeded), 1e6 from the origin: derivatives 0..p-1 at hi
  // (the last span, closed at the end: boundary::error) equal those at lo (the first span),
  // to rounding relative to the derivative's scale (ill-conditioned Taylor sums of degree 7:
  // 1e-9 for the (p-1)-th derivative, 1e-11 below).
  for (int p = 1; p <= 7; ++p) {
    for (unsigned seed = 0; seed < 20; ++seed) {
      std::mt19937_64 rng(1000 * static_cast<unsigned>(p) + seed);
      std::uniform_real_distribution<double> step(0.3, 1.4), val(-2, 2);
      const std::size_t n = static_cast<std::size_t>(p) + 2 + seed % 9;
      std::vector<double> x(n), y(2 * n);
      x[0] = 1e6;
      for (std::size_t i = 1; i < n; ++i) x[i] = x[i - 1] + step(rng);
      for (auto& v : y) v = val(rng);
      y[2 * n - 2] = y[0];
      y[2 * n - 1] = y[1];
      const auto s = sk::interpolate_periodic<double>(x, y, 2, p);
      for (std::size_t i = 0; i + 1 < n; ++i)
        for (std::size_t c = 0; c < 2; ++c)
          EXPECT_NEAR(s(x[i])[c], y[i * 2 + c], 1e-12 * 2) << "p = " << p << " seed " << seed;
      for (int k = 0; k < p; ++k) {
        const auto a = s.derivative(x.front(), k), b = s.derivative(x.back(), k);
        const double scale = derivative_bound(s, k);
        const double tol = (k + 1 == p && p >= 5 ? 1e-9 : 1e-11) * scale;
        for (std::size_t c = 0; c < 2; ++c)
          EXPECT_NEAR(a[c], b[c], tol) << "p = " << p << " seed " << seed << " k = " << k;
      }
    }
  }
}

}  // namespace
