// SPDX-License-Identifier: MIT
// Properties of cubic_spline on seeded random data (the seed is printed on failure):
// interpolation at the nodes, C2 by left and right limits at every knot (and where periodic
// splines close), reproduction of cubic and linear data, affine invariance of curves; and the
// same exactly with rational data.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using splinekit::rational;
using dend = splinekit::cubic_end<double>;

struct data {
  std::vector<double> x, y;
  std::size_t cols;
};

data random_data(std::mt19937& g, std::size_t n, std::size_t cols) {
  std::uniform_real_distribution<double> gap(0.05, 2.0), val(-3, 3);
  data d{{val(g)}, {}, cols};
  for (std::size_t i = 1; i < n; ++i) d.x.push_back(d.x.back() + gap(g));
  for (std::size_t i = 0; i < n * cols; ++i) d.y.push_back(val(g));
  return d;
}

std::vector<std::pair<dend, dend>> end_pairs(std::mt19937& g, std::size_t cols) {
  std::uniform_real_distribution<double> val(-3, 3);
  const auto v = [&] {
    std::vector<double> out(cols);
    for (auto& e : out) e = val(g);
    return out;
  };
  return {{dend::natural(), dend::natural()},
          {dend::not_a_knot(), dend::not_a_knot()},
          {dend::first_derivative(v()), dend::first_derivative(v())},
          {dend::second_derivative(v()), dend::second_derivative(v())},
          {dend::first_derivative(v()), dend::second_derivative(v())},
          {dend::not_a_knot(), dend::natural()},
          {dend::periodic(), dend::periodic()}};
}

// Largest |m-th derivative| over all knots (both sides) and columns, and the scale
// max|y| / h_min^m of an m-th derivative of this data: rounding in the coefficients is
// relative to these.
double derivative_scale(const splinekit::ppoly<double>& s, std::size_t m, const data& d) {
  double big = 0, ymax = 0, hmin = 1e300;
  std::vector<double> out(d.cols);
  for (std::size_t k = 0; k < s.segments(); ++k) {
    const double h = d.x[k + 1] - d.x[k];
    hmin = std::min(hmin, h);
    for (const double t : {0.0, h}) {
      s.eval_segment(k, t, out, m);
      for (const double o : out) big = std::max(big, std::fabs(o));
    }
  }
  for (const double v : d.y) ymax = std::max(ymax, std::fabs(v));
  return big + ymax / std::pow(hmin, static_cast<double>(m));
}

TEST(cubic_spline_property, interpolates_and_is_c2_at_every_knot) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    const std::size_t n = 2 + seed % 29, cols = 1 + seed % 3;
    data d = random_data(g, n, cols);
    for (const auto& [lo, hi] : end_pairs(g, cols)) {
      SCOPED_TRACE("ends " + std::to_string(static_cast<int>(lo.kind)) + "," +
                   std::to_string(static_cast<int>(hi.kind)));
      data e = d;
      if (lo.kind == splinekit::cubic_end_kind::periodic)
        for (std::size_t c = 0; c < cols; ++c) e.y[(n - 1) * cols + c] = e.y[c];
      const auto s = splinekit::cubic_spline<double>(e.x, e.y, cols, lo, hi);
      std::vector<double> l(cols), r(cols);
      // 1e-13 of each derivative's scale: the slope system is diagonally dominant, so its
      // solution carries only a few rounding errors; the Hermite coefficients add a few more.
      const double tol[3] = {1e-13 * derivative_scale(s, 0, e), 1e-13 * derivative_scale(s, 1, e),
                             1e-13 * derivative_scale(s, 2, e)};
      for (std::size_t i = 0; i < n; ++i) {
        s.eval(e.x[i], r);
        for (std::size_t c = 0; c < cols; ++c) EXPECT_NEAR(r[c], e.y[i * cols + c], tol[0]);
      }
      for (std::size_t k = 1; k + 1 < n; ++k)
        for (std::size_t m = 0; m <= 2; ++m) {
          s.eval_segment(k - 1, e.x[k] - e.x[k - 1], l, m);
          s.eval_segment(k, 0.0, r, m);
          for (std::size_t c = 0; c < cols; ++c)
            EXPECT_NEAR(l[c], r[c], tol[m]) << "knot " << k << " derivative " << m;
        }
      if (lo.kind == splinekit::cubic_end_kind::periodic)
        for (std::size_t m = 1; m <= 2; ++m) {
          s.eval_segment(n - 2, e.x[n - 1] - e.x[n - 2], l, m);
          s.eval_segment(0, 0.0, r, m);
          for (std::size_t c = 0; c < cols; ++c) EXPECT_NEAR(l[c], r[c], tol[m]) << "closure";
        }
    }
  }
}

TEST(cubic_spline_property, reproduces_cubic_and_linear_data) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> coef(-2, 2);
    const double a = coef(g), b = coef(g), c = coef(g), e = coef(g);
    const auto f = [&](double t) { return ((a * t + b) * t + c) * t + e; };
    const auto f1 = [&](double t) { return (3 * a * t + 2 * b) * t + c; };
    data d = random_data(g, 4 + seed % 20, 1);
    for (std::size_t i = 0; i < d.x.size(); ++i) d.y[i] = f(d.x[i]);
    const auto nak = splinekit::cubic_spline<double>(d.x, d.y);
    const auto cl =
        splinekit::cubic_spline<double>(d.x, d.y, 1, dend::first_derivative({f1(d.x.front())}),
                                        dend::first_derivative({f1(d.x.back())}));
    std::vector<double> lin(d.x.size());
    for (std::size_t i = 0; i < d.x.size(); ++i) lin[i] = c * d.x[i] + e;
    const auto nat = splinekit::natural_cubic_spline<double>(d.x, lin);
    double fmax = 0, lmax = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      fmax = std::max(fmax, std::fabs(d.y[i]));
      lmax = std::max(lmax, std::fabs(lin[i]));
    }
    // 1e-12 of the data's magnitude: x reaches ~40, so a cubic's terms are up to ~1e5 times
    // larger than the data's rounding unit; the reproduction is exact up to that rounding.
    const double xm = std::max(std::fabs(d.x.front()), std::fabs(d.x.back()));
    const double tol = 1e-14 * std::max(fmax, 2 * xm * xm * xm);
    for (double t = d.x.front(); t <= d.x.back(); t += 0.01) {
      EXPECT_NEAR(nak(t)[0], f(t), tol) << t;
      EXPECT_NEAR(cl(t)[0], f(t), tol) << t;
      EXPECT_NEAR(nat(t)[0], c * t + e, 1e-14 * std::max(lmax, 2 * xm)) << t;
    }
  }
}

TEST(cubic_spline_property, exact_with_rational_data) {
  using rend = splinekit::cubic_end<rational>;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    std::uniform_int_distribution<int> gap(1, 9), val(-20, 20);
    const std::size_t n = 4 + seed % 4;
    std::vector<rational> x{rational(val(g))}, y;
    for (std::size_t i = 1; i < n; ++i) x.push_back(x.back() + rational(gap(g), gap(g)));
    for (std::size_t i = 0; i < n; ++i) y.push_back(rational(val(g), gap(g)));
    std::vector<rational> yp = y;
    yp.back() = yp.front();
    const std::vector<std::pair<rend, rend>> ends{
        {rend::natural(), rend::natural()},
        {rend::not_a_knot(), rend::not_a_knot()},
        {rend::first_derivative({rational(1, 3)}), rend::second_derivative({rational(-2)})},
        {rend::periodic(), rend::periodic()}};
    for (const auto& [lo, hi] : ends) {
      const bool periodic = lo.kind == splinekit::cubic_end_kind::periodic;
      const auto s = splinekit::cubic_spline<rational>(x, periodic ? yp : y, 1, lo, hi);
      std::vector<rational> l(1), r(1);
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(s(x[i])[0], (periodic ? yp : y)[i]);
      for (std::size_t k = 1; k + 1 < n; ++k)
        for (std::size_t m = 0; m <= 3; ++m) {
          s.eval_segment(k - 1, x[k] - x[k - 1], l, m);
          s.eval_segment(k, rational(0), r, m);
          const bool nak_knot =
              lo.kind == splinekit::cubic_end_kind::not_a_knot && (k == 1 || k + 2 == n);
          if (m <= 2 || nak_knot) {
            EXPECT_EQ(l[0], r[0]) << "knot " << k << " order " << m;
          }
        }
    }
  }
}

std::vector<double> affine(const std::vector<double>& p, const std::array<double, 9>& a,
                           const std::array<double, 3>& b) {
  std::vector<double> out(p.size());
  for (std::size_t i = 0; i < p.size(); i += 3)
    for (std::size_t r = 0; r < 3; ++r)
      out[i + r] = a[3 * r] * p[i] + a[3 * r + 1] * p[i + 1] + a[3 * r + 2] * p[i + 2] + b[r];
  return out;
}

TEST(cubic_spline_property, curves_are_affine_invariant) {
  using kind = splinekit::parameterization;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> val(-5, 5), ang(0, 6.283);
    const std::size_t n = 2 + seed % 12;
    std::vector<double> p(3 * n);
    for (auto& v : p) v = val(g);
    std::array<double, 9> a{};
    for (auto& v : a) v = val(g);
    const std::array<double, 3> b{val(g), val(g), val(g)};
    // a rotation Rz(t1) Ry(t2) for the length-based parameters
    const double t1 = ang(g), t2 = ang(g);
    const double c1 = std::cos(t1), s1 = std::sin(t1), c2 = std::cos(t2), s2 = std::sin(t2);
    const std::array<double, 9> rot{c1 * c2, -s1, c1 * s2, s1 * c2, c1, s1 * s2, -s2, 0, c2};
    for (const auto k : {kind::uniform, kind::chord_length, kind::centripetal}) {
      const auto& m = k == kind::uniform ? a : rot;
      const auto s =
          splinekit::cubic_spline_curve<double>(p, 3, k, dend::natural(), dend::natural());
      const auto t = splinekit::cubic_spline_curve<double>(affine(p, m, b), 3, k, dend::natural(),
                                                           dend::natural());
      // one normalization: both run over [0, 1] (curve_parameters)
      EXPECT_EQ(s.domain().hi, 1.0);
      EXPECT_EQ(t.domain().hi, 1.0);
      double big = 0;
      for (const double v : p) big = std::max(big, std::fabs(v));
      for (double u = 0; u <= 1; u += 1.0 / 64) {
        const auto want = affine(s(u), m, b);
        const auto got = t(std::min(u, 1.0));
        // The transform scales by at most |a| ~ 15, the data by 5: 1e-12 of 100 covers the
        // rounding of both splines and of the transform.
        for (std::size_t r = 0; r < 3; ++r) EXPECT_NEAR(got[r], want[r], 1e-12 * 100 * big) << u;
      }
    }
  }
}

}  // namespace
