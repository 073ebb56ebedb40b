// SPDX-License-Identifier: MIT
// Properties of calculus.hpp on many random cases (fixed seeds): additivity of integrals,
// the derivative of the antiderivative (exactly, in rationals), every reported root verified
// by evaluation, and no root missed on random splines with planted roots (simple, double,
// triple, at breakpoints), near the origin, shifted by 1e6 and scaled by 1e-8 .. 1e8.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/calculus.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/rational.hpp>
#include <vector>

namespace {

using splinekit::rational;
constexpr double eps = std::numeric_limits<double>::epsilon();

// An affine map of the parameter: case 0 near the origin, 1 shifted by 1e6, 2 scaled by a
// random power of ten in 1e-8 .. 1e8.
struct affine {
  double shift = 0, scale = 1;
};
affine random_affine(std::mt19937_64& g, int kind) {
  if (kind == 1) return {1e6, 1};
  if (kind == 2) return {0, std::pow(10.0, std::uniform_real_distribution<double>(-8, 8)(g))};
  return {};
}

// A random B-spline of degree 0..5 on non-uniform knots with repeats, mapped by `a`.
splinekit::bspline<double> random_bspline(std::mt19937_64& g, const affine& a) {
  std::uniform_int_distribution<int> deg(0, 5), extra(0, 8), mult(1, 3);
  std::uniform_real_distribution<double> gap(0.05, 1.0), coef(-3, 3);
  const int p = deg(g);
  const std::size_t n = static_cast<std::size_t>(p + 1 + extra(g));
  std::vector<double> t(static_cast<std::size_t>(p + 1), 0.0);
  double x = 0;
  while (t.size() < n) {
    x += gap(g);
    for (int m = std::min(mult(g), p + 1); m > 0 && t.size() < n; --m) t.push_back(x);
  }
  x += gap(g);
  t.insert(t.end(), static_cast<std::size_t>(p + 1), x);
  for (double& v : t) v = a.shift + a.scale * v;
  std::vector<double> c(n);
  for (double& v : c) v = coef(g);
  return {p, t, c, 1};
}

double coefficient_scale(const splinekit::bspline<double>& s) {
  double m = 0;
  for (double v : s.control_points()) m = std::max(m, std::abs(v));
  return m * s.domain().length();
}

TEST(calculus_property, integrals_are_additive) {
  std::mt19937_64 g(1501);
  std::size_t checked = 0;
  for (int i = 0; i < 300; ++i) {
    const auto s = random_bspline(g, random_affine(g, i % 3));
    const auto d = s.domain();
    std::uniform_real_distribution<double> u(d.lo, d.hi);
    double a = u(g), b = u(g), c = u(g);
    if (i % 5 == 0) b = s.breakpoints()[s.breakpoints().size() / 2];  // a knot in the middle
    const double ab = splinekit::integral(s, a, b)[0], bc = splinekit::integral(s, b, c)[0],
                 ac = splinekit::integral(s, a, c)[0];
    // three sums of O(pieces) terms of at most the scale, each to a few ulps
    EXPECT_NEAR(ab + bc, ac, 64 * eps * coefficient_scale(s)) << "case " << i;
    // and the same through the ppoly and Bézier forms of the pieces
    EXPECT_NEAR(splinekit::integral(to_ppoly(s), a, c)[0], ac, 64 * eps * coefficient_scale(s));
    ++checked;
  }
  EXPECT_EQ(checked, 300U);
}

TEST(calculus_property, the_antiderivative_differentiates_back_exactly_in_rationals) {
  std::mt19937_64 g(1502);
  std::uniform_int_distribution<int> num(-20, 20), den(1, 9), deg(0, 4), extra(0, 5);
  for (int i = 0; i < 40; ++i) {
    const int p = deg(g);
    const std::size_t n = static_cast<std::size_t>(p + 1 + extra(g));
    std::vector<rational> t;
    rational x(num(g), den(g));
    for (std::size_t k = 0; k < n + static_cast<std::size_t>(p) + 1; ++k) {
      t.push_back(x);
      if (g() % 3 != 0) x += rational(den(g), den(g));  // repeats one time in three
    }
    if (!(t[static_cast<std::size_t>(p)] < t[n])) continue;
    std::size_t run = 1, worst = 1;  // a multiplicity above p + 1 is not a knot vector
    for (std::size_t k = 1; k < t.size(); ++k) {
      run = t[k] == t[k - 1] ? run + 1 : 1;
      worst = std::max(worst, run);
    }
    if (worst > static_cast<std::size_t>(p) + 1) continue;
    std::vector<rational> c(n);
    for (auto& v : c) v = rational(num(g), den(g));
    const splinekit::bspline<rational> s(p, t, c, 1);
    const auto f = splinekit::antiderivative(s);
    const auto d = s.domain();
    for (int k = 0; k <= 6; ++k) {
      const rational u = d.lo + (d.hi - d.lo) * rational(k, 6);
      EXPECT_EQ(f.derivative(u)[0], s(u)[0]) << "case " << i << " u = " << u;
      EXPECT_EQ(f(u)[0], splinekit::integral(s, d.lo, u)[0]);
    }
    const auto q = splinekit::antiderivative(to_ppoly(s));
    EXPECT_EQ(q(d.hi)[0], splinekit::integral(s)[0]);
  }
}

TEST(calculus_property, the_antiderivative_differentiates_back_in_double) {
  std::mt19937_64 g(1503);
  for (int i = 0; i < 200; ++i) {
    const auto s = random_bspline(g, random_affine(g, i % 3));
    const auto f = splinekit::antiderivative(s);
    const auto d = s.domain();
    double m = 0;
    for (double v : s.control_points()) m = std::max(m, std::abs(v));
    std::uniform_real_distribution<double> u(d.lo, d.hi);
    for (int k = 0; k < 10; ++k) {
      const double x = u(g);
      // F's coefficients are running sums up to the integral's scale; F' takes their
      // differences over knot spans: rounding ~ eps * (scale / span) * span = eps * scale,
      // relative to |s| ~ m, with the factor of the shortest span in the denominator.
      EXPECT_NEAR(f.derivative(x)[0], s(x)[0], 1e3 * eps * m * (1 + std::abs(d.lo) / d.length()))
          << "case " << i << " u = " << x;
    }
  }
}

// A piecewise polynomial on `breaks` equal to c * prod (u - r_i) on every piece (Taylor
// expansion in s = u - x_k: the product of the factors (s + (x_k - r_i)), in double).
splinekit::ppoly<double> planted(const std::vector<double>& breaks, const std::vector<double>& r,
                                 double c) {
  const std::size_t ord = r.size() + 1;
  std::vector<double> coef;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    std::vector<double> a{c};
    for (double ri : r) {
      std::vector<double> b(a.size() + 1, 0.0);
      for (std::size_t j = 0; j < a.size(); ++j) {
        b[j] += a[j] * (breaks[k] - ri);
        b[j + 1] += a[j];
      }
      a = b;
    }
    a.resize(ord, 0.0);
    coef.insert(coef.end(), a.begin(), a.end());
  }
  return {breaks, coef, ord, 1};
}

TEST(calculus_property, planted_roots_are_found_and_every_root_is_verified) {
  std::mt19937_64 g(1504);
  std::size_t planted_total = 0, multiple = 0, at_breaks = 0;
  for (int i = 0; i < 3000; ++i) {
    const affine a = random_affine(g, i % 3);
    std::uniform_real_distribution<double> unit(0, 1);
    // 1-4 distinct roots in (0.05, 0.95), at least 0.02 apart, multiplicities 1-3 (total <= 6)
    std::vector<double> distinct;
    const std::size_t want = 1 + g() % 4;
    for (int tries = 0; tries < 50 && distinct.size() < want; ++tries) {
      const double r = 0.05 + 0.9 * unit(g);
      if (std::none_of(distinct.begin(), distinct.end(),
                       [&](double x) { return std::abs(x - r) < 0.02; }))
        distinct.push_back(r);
    }
    std::sort(distinct.begin(), distinct.end());
    std::vector<int> mult(distinct.size(), 1);
    int degree = static_cast<int>(distinct.size());
    for (auto& m : mult) {
      const int up = static_cast<int>(g() % 3);  // 0, 1 or 2 more
      if (degree + up <= 6) {
        m += up;
        degree += up;
      }
    }
    // breakpoints: random, and every other case one exactly at a planted root
    std::vector<double> br{0.0, 1.0};
    for (int k = 0; k < 3; ++k) br.push_back(unit(g));
    if (i % 2 == 0) {
      br.push_back(distinct[g() % distinct.size()]);
      ++at_breaks;
    }
    std::vector<double> roots_u;
    for (double& x : br) x = a.shift + a.scale * x;
    for (double r : distinct) roots_u.push_back(a.shift + a.scale * r);
    std::sort(br.begin(), br.end());
    br.erase(std::unique(br.begin(), br.end()), br.end());
    std::vector<double> factors;
    for (std::size_t k = 0; k < distinct.size(); ++k)
      for (int m = 0; m < mult[k]; ++m) factors.push_back(roots_u[k]);
    // scaled so that the values are O(1) whatever the parameter scale
    const double c = (i % 4 == 0 ? -1 : 1) / std::pow(a.scale, static_cast<double>(factors.size()));
    const auto s = planted(br, factors, c);
    const auto got = splinekit::roots(s).roots;
    // Every planted root is found: within 1e-9 of the span for simple roots; a root of
    // multiplicity m moves by (rounding / |p^(m)|)^(1/m): 1e-6 for double, 1e-3 for triple
    // (the planted coefficients carry ~1e-12 of rounding; its cube root is 1e-4).
    for (std::size_t k = 0; k < roots_u.size(); ++k) {
      const double tol = a.scale * (mult[k] == 1   ? 1e-9
                                    : mult[k] == 2 ? 1e-6
                                                   : 1e-3) +
                         8 * eps * std::abs(roots_u[k]);
      const bool found = std::any_of(got.begin(), got.end(),
                                     [&](double x) { return std::abs(x - roots_u[k]) <= tol; });
      EXPECT_TRUE(found) << "case " << i << ": planted root " << roots_u[k] << " (multiplicity "
                         << mult[k] << ") missed";
      ++planted_total;
      multiple += mult[k] > 1 ? 1 : 0;
    }
    // Every reported root is near a planted one (nothing spurious) and verified by evaluation:
    // |s| at it is within the rounding level of the values (the solver's own tolerance).
    for (double x : got) {
      const bool near = std::any_of(roots_u.begin(), roots_u.end(), [&](double r) {
        return std::abs(x - r) <= a.scale * 1e-3 + 8 * eps * std::abs(r);
      });
      EXPECT_TRUE(near) << "case " << i << ": spurious root " << x;
      // |s(x)| <= 1e-12 (values are O(1)) plus what 4 ulps of x move s by (at 1e6 offsets)
      const double ulp = std::nextafter(std::abs(x), 2 * std::abs(x) + 1) - std::abs(x);
      EXPECT_LE(std::abs(s(x)[0]), 1e-12 + 4 * ulp * std::abs(s.derivative(x)[0]))
          << "case " << i << " root " << x;
    }
    // Simple and double roots come out exactly once.
    const bool low = std::all_of(mult.begin(), mult.end(), [](int m) { return m <= 2; });
    if (low) {
      EXPECT_EQ(got.size(), roots_u.size())
          << "case " << i << " " << testing::PrintToString(got) << " planted "
          << testing::PrintToString(roots_u) << " multiplicities " << testing::PrintToString(mult);
    }
  }
  EXPECT_GT(planted_total, 5000U);
  EXPECT_GT(multiple, 1500U);
  EXPECT_EQ(at_breaks, 1500U);
}

TEST(calculus_property, no_sign_change_is_missed_on_random_bsplines) {
  std::mt19937_64 g(1505);
  std::size_t roots_seen = 0;
  for (int i = 0; i < 300; ++i) {
    const auto s = random_bspline(g, random_affine(g, i % 3));
    const auto d = s.domain();
    const double y = std::uniform_real_distribution<double>(-1, 1)(g);
    const auto r = splinekit::solve(s, y);
    // dense samples: each sign change of s - y between neighbours must hold a reported root
    const int m = 2000;
    double prev_u = d.lo, prev = s(d.lo)[0] - y;
    for (int k = 1; k <= m; ++k) {
      const double u = k == m ? d.hi : d.lo + d.length() * k / m;
      const double v = s(u)[0] - y;
      if ((prev < 0 && v > 0) || (prev > 0 && v < 0)) {
        const bool has = std::any_of(r.roots.begin(), r.roots.end(),
                                     [&](double x) { return x >= prev_u && x <= u; });
        EXPECT_TRUE(has) << "case " << i << ": sign change in [" << prev_u << ", " << u << "]";
      }
      prev_u = u;
      prev = v;
    }
    // every root verified: s - y changes sign within a few ulps of it, or is within the
    // rounding level (8 (p + 2) eps max(|c|, |y|)) there, or s jumps across y at a knot
    double m_c = std::abs(y);
    for (double v : s.control_points()) m_c = std::max(m_c, std::abs(v));
    for (double x : r.roots) {
      const double h = 8 * eps * std::max(std::abs(x), d.length());
      const double lv = s(std::max(d.lo, x - h))[0] - y, rv = s(std::min(d.hi, x + h))[0] - y;
      const bool ok = std::abs(s(x)[0] - y) <= 8 * (s.degree() + 2) * eps * m_c ||
                      (lv <= 0 && rv >= 0) || (lv >= 0 && rv <= 0);
      EXPECT_TRUE(ok) << "case " << i << " root " << x << " s - y = " << s(x)[0] - y;
      ++roots_seen;
    }
  }
  EXPECT_GT(roots_seen, 300U);
}

}  // namespace
