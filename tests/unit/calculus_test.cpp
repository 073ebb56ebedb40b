// SPDX-License-Identifier: MIT
// calculus.hpp: exact rational integrals of the scope text's basis functions, closed forms on
// every form, the boundary rules beyond the domain, the NURBS quadrature against composite
// Simpson, antiderivatives of every form, solve at flat pieces, double and triple roots,
// roots at knots and across jumps, curves, extrema (kinks, plateaus, ends), and the errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/calculus.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/rational.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <utility>
#include <vector>

#include "random_values.hpp"

namespace {

using splinekit::boundary;
using splinekit::rational;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double eps = std::numeric_limits<double>::epsilon();

TEST(calculus, scope_text_basis_integrals_are_exact) {
  // int B_{i,k} = (t_{i+k} - t_i) / k (order k = degree + 1), on knot vectors with repeated
  // knots, exactly. Each basis function of the knots t is basis function i + p of t padded
  // with p more copies of each end knot (B_{i,p} depends on t_i .. t_{i+p+1} only), whose
  // domain covers every support.
  const std::vector<std::vector<rational>> knot_sets{
      {0, 1, 2, 3, 4},  // the scope text's exercise knots
      {0, 0, rational(1, 3), 1, 1, 1, rational(5, 2), 4},
      {-2, rational(-1, 7), rational(-1, 7), rational(3, 5), 2, 2, rational(9, 2), 7, 11}};
  std::size_t checked = 0;
  for (const auto& t : knot_sets)
    for (int p = 0; p <= 3; ++p) {
      if (t.size() < static_cast<std::size_t>(p) + 2) continue;
      std::vector<rational> padded(static_cast<std::size_t>(p), t.front());
      padded.insert(padded.end(), t.begin(), t.end());
      padded.insert(padded.end(), static_cast<std::size_t>(p), t.back());
      std::size_t run = 1, worst = 1;  // skip knots repeated more than p + 1 times
      for (std::size_t k = 1; k < padded.size(); ++k) {
        run = padded[k] == padded[k - 1] ? run + 1 : 1;
        worst = std::max(worst, run);
      }
      if (worst > static_cast<std::size_t>(p) + 1) continue;
      const std::size_t n = padded.size() - static_cast<std::size_t>(p) - 1;
      for (std::size_t i = 0; i + static_cast<std::size_t>(p) + 1 < t.size(); ++i) {
        std::vector<rational> c(n, rational(0));
        c[i + static_cast<std::size_t>(p)] = 1;
        const splinekit::bspline<rational> b(p, padded, c, 1);
        const rational want = (t[i + static_cast<std::size_t>(p) + 1] - t[i]) / rational(p + 1);
        EXPECT_EQ(splinekit::integral(b)[0], want) << "p = " << p << " i = " << i;
        const auto d = b.domain();
        EXPECT_EQ(splinekit::antiderivative(b)(d.hi)[0], want);
        EXPECT_EQ(splinekit::integral(to_ppoly(b))[0], want);
        ++checked;
      }
    }
  EXPECT_GT(checked, 20U);
  // The scope text's B_{0,2} on [0, 1, 2, 3, 4]: u on [0, 1], 2 - u on [1, 2]; area 1, and
  // 1/2 from 0 to 1 (the padded spline of degree 1 on 0, 0, 1, 2, 3, 4, 4).
  const splinekit::bspline<rational> b02(1, {0, 0, 1, 2, 3, 4, 4}, {0, 1, 0, 0, 0}, 1);
  EXPECT_EQ(splinekit::integral(b02, rational(0), rational(1))[0], rational(1, 2));
  EXPECT_EQ(splinekit::integral(b02, rational(1, 2), rational(3, 2))[0], rational(3, 4));
}

TEST(calculus, closed_forms_on_every_form) {
  // u^2 on [0, 3] as a ppoly, a Bézier curve (on [0, 1]: u^2), a B-spline, a Hermite spline
  // and a uniform cubic spline (both reproduce u^2 exactly from exact data).
  const splinekit::ppoly<rational> q({0, 1, 3}, {0, 0, 1, 1, 2, 1}, 3, 1);
  EXPECT_EQ(splinekit::integral(q)[0], rational(9));
  EXPECT_EQ(splinekit::integral(q, rational(1, 2), rational(2))[0],
            rational(8, 3) - rational(1, 24));
  EXPECT_EQ(splinekit::integral(q, rational(2), rational(1, 2))[0],
            -(rational(8, 3) - rational(1, 24)));
  EXPECT_EQ(splinekit::integral(q, rational(2), rational(2))[0], rational(0));
  const splinekit::bezier<rational> bz({0, 0, 1}, 1);  // Bernstein: u^2
  EXPECT_EQ(splinekit::integral(bz)[0], rational(1, 3));
  EXPECT_EQ(splinekit::integral(to_bspline(q))[0], rational(9));
  // Hermite u^2 with the tangents 2u at keys 0, 1, 3
  const std::vector<double> hp{0, 1, 9}, hm{0, 2, 6};
  const splinekit::hermite_spline<double> h(hp, hm, 1, {{0, 1, 3}});
  EXPECT_NEAR(splinekit::integral(h)[0], 9.0, 16 * eps * 9);
  // a uniform cubic spline through y = u^2 with the exact second derivative 2 at both ends
  std::vector<double> y;
  for (int k = 0; k <= 6; ++k) y.push_back(0.25 * k * 0.25 * k);
  const splinekit::uniform_cubic_spline<double> u(
      0.0, 0.25, y, 1, splinekit::cubic_end<double>::second_derivative({2.0}),
      splinekit::cubic_end<double>::second_derivative({2.0}));
  EXPECT_NEAR(splinekit::integral(u)[0], 1.5 * 1.5 * 1.5 / 3, 64 * eps);
  // a 2-D curve: a vector, one integral per coordinate
  const splinekit::ppoly<double> c({0, 1}, {1, 0, 0, 1, 0, 0}, 3, 2);  // (1, u)
  EXPECT_THAT(splinekit::integral(c), ElementsAre(1.0, 0.5));
}

TEST(calculus, beyond_the_domain_follows_the_boundary_policy) {
  const splinekit::ppoly<rational> q({0, 1}, {0, 0, 1}, 3, 1);  // u^2 on [0, 1]
  EXPECT_EQ(splinekit::integral(q, rational(-1), rational(2), boundary::extrapolate)[0],
            rational(3));  // (8 + 1) / 3
  EXPECT_EQ(splinekit::integral(q, rational(-1), rational(2), boundary::clamp)[0],
            rational(1, 3) + rational(1));  // 0 on [-1, 0], 1 on [1, 2]
  EXPECT_THAT(
      [&] { (void)splinekit::integral(q, rational(0), rational(2)); },
      ThrowsMessage<splinekit::out_of_domain>(HasSubstr("b = 2 is outside the domain [0, 1]")));
  const splinekit::bspline<double> b(2, {0, 0, 0, 1, 1, 1}, {1, 0, 1}, 1);
  // extrapolated like s(u, extrapolate): compare with the ppoly form's extrapolation
  EXPECT_NEAR(splinekit::integral(b, -0.5, 1.5, boundary::extrapolate)[0],
              splinekit::integral(to_ppoly(b), -0.5, 1.5, boundary::extrapolate)[0], 1e-14);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { (void)splinekit::integral(b, nan, 1.0, boundary::clamp); },
              ThrowsMessage<splinekit::out_of_domain>(HasSubstr("a = nan is not finite")));
}

TEST(calculus, a_ppoly_continued_beyond_its_domain_integrates_to_rounding) {
  // The integral of a natural cubic spline continued past both ends, against the exact
  // integral of the same (double) coefficients in rationals, written out here term by term
  // (sum_j c_j ((u1 - x_k)^(j+1) - (u0 - x_k)^(j+1)) / (j + 1), the end segments' polynomials
  // continued). The continuation is built from the power-basis coefficients: de Casteljau
  // beyond [0, 1] on the rounded Bézier points lost up to 1.7e-12 of the value here. Bound:
  // 64 eps of the sum of |terms| (a few dozen well-conditioned products and sums).
  std::mt19937_64 rng(1222);
  std::uniform_real_distribution<double> step(0.1, 0.5), val(-1, 1);
  for (const double offset : {0.0, 1e6, -3e8}) {
    for (int trial = 0; trial < 8; ++trial) {
      // odd trials: noise; even: samples of a smooth function, whose small cubic terms are
      // where the old continuation lost most (its error did not scale with them)
      const bool smooth = trial % 2 == 0;
      std::vector<double> x{offset}, y{smooth ? 0.0 : val(rng)};
      for (int i = 1; i < 30; ++i) {
        x.push_back(x.back() + step(rng));
        y.push_back(smooth ? std::sin(x.back() - offset) : val(rng));
      }
      const auto s = splinekit::natural_cubic_spline<double>(x, y);
      const auto bp = s.breakpoints();
      const std::size_t n = s.segments();
      for (const double ext : {0.5, 2.0, 20.0}) {
        for (const auto& [a, b] : std::vector<std::pair<double, double>>{
                 {x[3], x.back() + ext}, {x[0] - ext, x[20]}, {x.back() + ext, x[0] - ext}}) {
          const double lo = std::min(a, b), hi = std::max(a, b);
          rational want(0);
          double scale = 0;
          for (std::size_t k = 0; k < n; ++k) {
            const double u0 = k == 0 ? std::min(lo, bp[0]) : bp[k];
            const double u1 = k + 1 == n ? std::max(hi, bp[n]) : bp[k + 1];
            const double c0 = std::max(u0, lo), c1 = std::min(u1, hi);
            if (!(c0 < c1)) continue;
            const rational xk = rational::from_double(bp[k]);
            const rational r0 = rational::from_double(c0) - xk, r1 = rational::from_double(c1) - xk;
            rational p0 = r0, p1 = r1;
            for (int j = 0; j <= 3; ++j) {
              const double c = s.coefficient(k, static_cast<std::size_t>(j), 0);
              want += rational::from_double(c) * (p1 - p0) / rational(j + 1);
              scale +=
                  std::abs(c) *
                  (std::pow(std::abs(c1 - bp[k]), j + 1) + std::pow(std::abs(c0 - bp[k]), j + 1)) /
                  (j + 1);
              p0 *= r0;
              p1 *= r1;
            }
          }
          if (b < a) want = -want;
          const double got = splinekit::integral(s, a, b, boundary::extrapolate)[0];
          EXPECT_LE(std::abs(got - static_cast<double>(want)), 64 * 2.2e-16 * scale)
              << offset << " " << trial << " " << ext << " [" << a << ", " << b << "]";
        }
      }
    }
  }
}

// Composite Simpson on n intervals: an independent reference for the NURBS quadrature.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(a + i * h);
  return s * h / 3;
}

TEST(calculus, nurbs_integral_by_gauss_kronrod_with_its_error_estimate) {
  // A rational quadratic with weights 1, 3, 1 and a cubic NURBS with uneven weights.
  const splinekit::nurbs<double> a(splinekit::knot_vector<double>({0, 0, 0, 1, 1, 1}, 2), {0, 2, 1},
                                   {1, 3, 1}, 1);
  const splinekit::nurbs<double> c(
      splinekit::knot_vector<double>({0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1}, 3), {1, -2, 0.5, 3, 1, -1},
      {1, 0.2, 4, 1, 0.5, 2}, 1);
  for (const auto* s : {&a, &c}) {
    auto f = [&](double u) { return (*s)(u)[0]; };
    // Simpson with 2e4 intervals per knot span: error ~ h^4 |f''''| / 180, far below 1e-13
    double ref = 0;
    const auto br = s->breakpoints();
    for (std::size_t k = 0; k + 1 < br.size(); ++k) ref += simpson(f, br[k], br[k + 1], 20000);
    const auto r = splinekit::integral_estimate(*s, 0.0, 1.0, 1e-12);
    EXPECT_LE(r.error, 1e-12);
    EXPECT_NEAR(r.value[0], ref, 1e-12);
    EXPECT_NEAR(splinekit::integral(*s)[0], ref, 1e-12);  // the default tolerance is tighter
    EXPECT_NEAR(splinekit::integral(*s, 0.8, 0.1)[0], -splinekit::integral(*s, 0.1, 0.8)[0], 1e-13);
  }
  // All weights equal: the polynomial B-spline's exact integral.
  const splinekit::nurbs<double> e(splinekit::knot_vector<double>({0, 0, 0, 0.5, 1, 1, 1}, 2),
                                   {1, 4, -2, 3}, {2, 2, 2, 2}, 1);
  const splinekit::bspline<double> eb(2, {0, 0, 0, 0.5, 1, 1, 1}, {1, 4, -2, 3}, 1);
  EXPECT_NEAR(splinekit::integral(e)[0], splinekit::integral(eb)[0], 1e-14);
  // No antiderivative form: a clear error.
  EXPECT_THAT([&] { splinekit::antiderivative(e); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("a NURBS curve has no antiderivative form")));
}

TEST(calculus, antiderivatives_of_every_form) {
  // B-spline (unclamped knots: F(lo) = 0 by the constant), Bézier, ppoly with a jump, Hermite
  // (ppoly of order 5), uniform (bspline of degree 4), twice.
  const splinekit::bspline<rational> b(2, {0, 1, 2, 3, 4, 5, 6}, {1, -2, 3, 5}, 1);
  const auto fb = splinekit::antiderivative(b);
  EXPECT_EQ(fb.degree(), 3);
  EXPECT_EQ(fb(b.domain().lo)[0], rational(0));
  const auto br = b.breakpoints();
  for (std::size_t k = 0; k < br.size(); ++k)
    for (const rational& f : {rational(0), rational(1, 3)}) {
      if (k + 1 == br.size() && f != rational(0)) continue;
      const rational u = k + 1 < br.size() ? br[k] + f * (br[k + 1] - br[k]) : br[k];
      EXPECT_EQ(fb.derivative(u)[0], b(u)[0]) << "u = " << u;
      EXPECT_EQ(fb(u)[0], splinekit::integral(b, b.domain().lo, u)[0]);
    }
  const splinekit::bezier<rational> bz({1, -1, 2, 0}, 1);
  const auto fz = splinekit::antiderivative(bz, 2);
  EXPECT_EQ(fz.degree(), 5);
  EXPECT_EQ(fz.derivative(rational(1, 3), 2)[0], bz(rational(1, 3))[0]);
  const splinekit::ppoly<rational> q({0, 1, 2}, {1, 1, 5, -2}, 2, 1);  // a jump at 1
  const auto fq = splinekit::antiderivative(q);
  EXPECT_EQ(fq.order(), 3U);
  EXPECT_EQ(fq(rational(1))[0], rational(3, 2));  // continuous: the left part's area
  EXPECT_EQ(fq(rational(2))[0], rational(3, 2) + rational(4));
  const std::vector<double> hp{0, 1, 0}, hm{1, 0, -1};
  const splinekit::hermite_spline<double> h(hp, hm, 1);
  const splinekit::ppoly<double> fh = splinekit::antiderivative(h);
  EXPECT_EQ(fh.order(), 5U);
  const splinekit::uniform_cubic_spline<double> u(0.0, 0.5, std::vector<double>{0, 1, 0, 2});
  const splinekit::bspline<double> fu = splinekit::antiderivative(u);
  EXPECT_EQ(fu.degree(), 4);
  for (double x : {0.0, 0.3, 0.5, 1.2, 1.5}) {
    EXPECT_NEAR(fh.derivative(x)[0], h(x)[0], 1e-15);
    EXPECT_NEAR(fu.derivative(x)[0], u(x)[0], 1e-14);
  }
  EXPECT_THAT([&] { (void)splinekit::antiderivative(q, -1); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("derivative order = -1")));
}

TEST(calculus, solve_reports_flat_pieces_as_intervals) {
  // 2 on [0, 1], then 2 + (u - 1) on [1, 2], then 3 on [2, 3] and [3, 4] (merged), then
  // 3 - (u - 4)^2 on [4, 5].
  const splinekit::ppoly<double> s({0, 1, 2, 3, 4, 5},
                                   {2, 0, 0, 2, 1, 0, 3, 0, 0, 3, 0, 0, 3, 0, -1}, 3, 1);
  const auto r2 = splinekit::solve(s, 2.0);
  ASSERT_EQ(r2.intervals.size(), 1U);
  EXPECT_EQ(r2.intervals[0], (splinekit::interval<double>{0, 1}));
  EXPECT_THAT(r2.roots, ElementsAre(5.0));  // 3 - 1 at the end; 1 is inside the interval
  const auto r3 = splinekit::solve(s, 3.0);
  ASSERT_EQ(r3.intervals.size(), 1U);
  EXPECT_EQ(r3.intervals[0], (splinekit::interval<double>{2, 4}));
  EXPECT_TRUE(r3.roots.empty());
  const auto part = splinekit::solve(s, 3.0, 2.5, 3.5);  // clipped to [a, b]
  ASSERT_EQ(part.intervals.size(), 1U);
  EXPECT_EQ(part.intervals[0], (splinekit::interval<double>{2.5, 3.5}));
}

TEST(calculus, roots_at_knots_are_reported_once_and_jumps_count) {
  // u - 1 on [0, 1], (u - 1) on [1, 2] as separate pieces: the root at the knot 1, once.
  const splinekit::ppoly<double> s({0, 1, 2}, {-1, 1, 0, 1}, 2, 1);
  EXPECT_THAT(splinekit::roots(s).roots, ElementsAre(1.0));
  // a jump across 0 at 1: -1 then +1 (SciPy's discontinuity=True); off: no root
  const splinekit::ppoly<double> j({0, 1, 2}, {-1, 0, 1, 0}, 2, 1);
  EXPECT_THAT(splinekit::roots(j).roots, ElementsAre(1.0));
  EXPECT_TRUE(splinekit::roots(j, {.discontinuity = false}).roots.empty());
  // a B-spline with a root exactly at an interior knot: |u - 1| on [0, 2]
  const splinekit::bspline<double> v(1, {0, 0, 1, 2, 2}, {1, 0, 1}, 1);
  EXPECT_THAT(splinekit::roots(v).roots, ElementsAre(1.0));
}

TEST(calculus, double_and_triple_roots) {
  // (u - 1/3)^2 (u - 2) on [0, 3] and (u - 0.7)^3 on [0, 1]: one root each, to rounding.
  const splinekit::ppoly<double> dbl({0, 3}, {-2.0 / 9, 1 + 4.0 / 9, -(2 + 2.0 / 3), 1}, 4, 1);
  const auto r = splinekit::roots(dbl).roots;
  ASSERT_EQ(r.size(), 2U);
  EXPECT_NEAR(r[0], 1.0 / 3, 1e-7);  // a double root moves by sqrt(rounding / |p''|)
  EXPECT_NEAR(r[1], 2.0, 4 * eps);
  // (u - 0.7)^3 = u^3 - 2.1 u^2 + 1.47 u - 0.343, as a B-spline
  const auto tp =
      splinekit::to_bspline(splinekit::ppoly<double>({0, 1}, {-0.343, 1.47, -2.1, 1}, 4, 1));
  const auto rt = splinekit::roots(tp).roots;
  ASSERT_FALSE(rt.empty());
  for (double x : rt) EXPECT_NEAR(x, 0.7, 1e-5);  // a triple root moves by cbrt(rounding)
  // touching from above: u^2 + 0 has its root at 0 = the domain's start
  const splinekit::ppoly<double> sq({-1, 1}, {1, -2, 1}, 3, 1);  // (s - 1)^2, s = u + 1
  EXPECT_THAT(splinekit::roots(sq).roots, ElementsAre(0.0));
}

TEST(calculus, curves_solve_for_one_coordinate) {
  const auto circle = splinekit::nurbs<double>::circle({0, 0}, 2.0);
  const auto r = splinekit::solve(circle, 1.0, {.component = 0});  // x = 1: two parameters
  ASSERT_EQ(r.roots.size(), 2U);
  for (double u : r.roots) EXPECT_NEAR(circle(u)[0], 1.0, 1e-14);
  EXPECT_THAT([&] { (void)splinekit::solve(circle, 1.0); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("the curve has dim = 2; say which coordinate")));
  EXPECT_THAT(
      [&] { (void)splinekit::solve(circle, 1.0, {.component = 2}); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("component = 2 is not a coordinate")));
  const auto e = splinekit::extrema(circle, {.component = 1});
  ASSERT_EQ(e.maxima.size(), 1U);
  ASSERT_EQ(e.minima.size(), 1U);
  EXPECT_NEAR(circle(e.maxima[0])[1], 2.0, 1e-14);
  EXPECT_NEAR(circle(e.minima[0])[1], -2.0, 1e-14);
}

TEST(calculus, extrema_kinks_plateaus_and_ends) {
  // sin-like cubic spline through 0, 1, 0, -1, 0 on [0, 4]: max near 1, min near 3.
  const auto s = splinekit::natural_cubic_spline<double>(std::vector<double>{0, 1, 2, 3, 4},
                                                         std::vector<double>{0, 1, 0, -1, 0});
  const auto e = splinekit::extrema(s);
  ASSERT_EQ(e.maxima.size(), 1U);
  ASSERT_EQ(e.minima.size(), 1U);
  EXPECT_NEAR(s.derivative(e.maxima[0])[0], 0.0, 1e-14);
  EXPECT_NEAR(e.maxima[0] + e.minima[0], 4.0, 1e-13);  // odd symmetry about 2
  const auto with_ends = splinekit::extrema(s, {.ends = true});
  EXPECT_THAT(with_ends.minima, ElementsAre(0.0, e.minima[0]));
  EXPECT_THAT(with_ends.maxima, ElementsAre(e.maxima[0], 4.0));
  // a kink: the hat 0 -> 1 -> 0 of degree 1 has its maximum at the knot 1
  const splinekit::bspline<double> hat(1, {0, 0, 1, 2, 2}, {0, 1, 0}, 1);
  EXPECT_THAT(splinekit::extrema(hat).maxima, ElementsAre(1.0));
  EXPECT_TRUE(splinekit::extrema(hat).minima.empty());
  // a plateau on top: 0 -> 1 on [0, 1], 1 on [1, 2], 1 -> 0 on [2, 3]: the maximum at 1
  const splinekit::ppoly<double> top({0, 1, 2, 3}, {0, 1, 1, 0, 1, -1}, 2, 1);
  EXPECT_THAT(splinekit::extrema(top).maxima, ElementsAre(1.0));
  // a constant has none
  const splinekit::ppoly<double> flat({0, 1}, {5}, 1, 1);
  EXPECT_TRUE(splinekit::extrema(flat, {.ends = true}).maxima.empty());
}

TEST(calculus, solve_beyond_the_domain) {
  const splinekit::ppoly<double> q({0, 1}, {-4, 0, 1}, 3, 1);  // u^2 - 4 on [0, 1]
  EXPECT_TRUE(splinekit::roots(q).roots.empty());
  const auto r = splinekit::solve(q, 0.0, -3.0, 3.0, {.bounds = boundary::extrapolate});
  EXPECT_THAT(r.roots, ElementsAre(-2.0, 2.0));
  const auto c = splinekit::solve(q, -4.0, -3.0, 3.0, {.bounds = boundary::clamp});
  ASSERT_EQ(c.intervals.size(), 1U);  // clamped at u^2 - 4 = -4 on [-3, 0]
  EXPECT_EQ(c.intervals[0], (splinekit::interval<double>{-3, 0}));
  EXPECT_THAT(
      [&] { (void)splinekit::solve(q, 0.0, -3.0, 1.0); },
      ThrowsMessage<splinekit::out_of_domain>(HasSubstr("a = -3 is outside the domain [0, 1]")));
}

TEST(calculus, coordinates_near_the_largest_double_do_not_overflow) {
  // Valid input never gives inf or NaN: the mean of the pieces' control points term by term
  // where their sum overflows.
  const double big = std::numeric_limits<double>::max();
  const splinekit::bspline<double> b(1, {0, 0, 1, 1}, {big, big}, 1);
  EXPECT_EQ(splinekit::integral(b)[0], big);
  EXPECT_DOUBLE_EQ(splinekit::integral(b, 0.25, 0.75)[0], big / 2);  // to 4 ulps: a cut piece
  const splinekit::bspline<double> c(1, {0, 0, 1, 1}, {big, -big}, 1);
  EXPECT_THAT(splinekit::roots(c).roots, ElementsAre(0.5));
}

}  // namespace
