// SPDX-License-Identifier: MIT
// Round trips between ppoly, Bézier segments and B-splines on seeded random data (the seed is
// printed on failure): exact with rational, to rounding with double.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <splinekit/convert.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using splinekit::rational;

TEST(convert_property, ppoly_bezier_round_trip_is_exact) {
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    std::uniform_int_distribution<int> small(1, 7), val(-30, 30);
    const std::size_t order = 1 + seed % 6, dim = 1 + seed % 3, segs = 1 + seed % 5;
    std::vector<rational> x{rational(val(g))}, c;
    for (std::size_t k = 0; k < segs; ++k) x.push_back(x.back() + rational(small(g), small(g)));
    for (std::size_t i = 0; i < segs * order * dim; ++i) c.emplace_back(val(g), small(g));
    const splinekit::ppoly<rational> p(x, c, order, dim);
    const auto back = splinekit::to_ppoly(p.bezier_segments());
    EXPECT_TRUE(std::equal(back.coefficients().begin(), back.coefficients().end(), c.begin()));
    EXPECT_TRUE(std::equal(back.breakpoints().begin(), back.breakpoints().end(), x.begin()));
    // and through a B-spline (jumps where the random pieces disagree)
    for (const auto kn : {splinekit::bspline_knots::minimal, splinekit::bspline_knots::bezier}) {
      const auto b = splinekit::to_bspline(p, kn);
      for (std::size_t k = 0; k < segs; ++k)
        for (int i = 0; i < 4; ++i) {
          const rational t = x[k] + (x[k + 1] - x[k]) * rational(i, 4);
          EXPECT_EQ(b(t), p(t)) << t;
        }
    }
  }
}

TEST(convert_property, bspline_ppoly_bspline_recovers_knots_and_points) {
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    std::uniform_int_distribution<int> val(-50, 50), gap(1, 5);
    const int p = 1 + static_cast<int>(seed % 4);
    const std::size_t dim = 1 + seed % 2;
    std::uniform_int_distribution<int> mult(1, p);
    std::vector<rational> t(static_cast<std::size_t>(p + 1), rational(0));
    rational u(0);
    for (int k = 0; k < 3 + static_cast<int>(seed % 4); ++k) {
      u += rational(gap(g), gap(g));
      for (int m = mult(g); m > 0; --m) t.push_back(u);
    }
    u += rational(1);
    for (int i = 0; i <= p; ++i) t.push_back(u);
    const std::size_t ncp = t.size() - static_cast<std::size_t>(p) - 1;
    std::vector<rational> cp;
    for (std::size_t i = 0; i < ncp * dim; ++i) cp.emplace_back(val(g), gap(g));
    const splinekit::bspline<rational> b(p, t, cp, dim);
    const auto again = splinekit::to_bspline(splinekit::to_ppoly(b));
    // Random control points give exactly the continuity the knots allow (fixed seeds: checked).
    EXPECT_TRUE(std::equal(again.knots().values().begin(), again.knots().values().end(), t.begin(),
                           t.end()));
    EXPECT_TRUE(std::equal(again.control_points().begin(), again.control_points().end(), cp.begin(),
                           cp.end()));
  }
}

TEST(convert_property, double_round_trips_to_rounding) {
  using dend = splinekit::cubic_end<double>;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> gap(0.05, 2), val(-3, 3);
    const std::size_t n = 3 + seed % 25, cols = 1 + seed % 3;
    std::vector<double> x{val(g)}, y;
    for (std::size_t i = 1; i < n; ++i) x.push_back(x.back() + gap(g));
    for (std::size_t i = 0; i < n * cols; ++i) y.push_back(val(g));
    const auto s = splinekit::cubic_spline<double>(x, y, cols, dend::natural(), dend::not_a_knot());
    const auto b = splinekit::to_bspline(s);
    // The default tolerance sees through rounding: a C2 spline has simple interior knots, and
    // the not-a-knot end none at x_{n-2}.
    for (std::size_t i = 1; i + 2 < n; ++i) EXPECT_EQ(b.knots().multiplicity(x[i]), 1u) << i;
    EXPECT_EQ(b.knots().multiplicity(x[n - 2]), 0u);  // not-a-knot: one cubic across x_{n-2}
    const auto c0 = splinekit::to_bspline(s, splinekit::bspline_knots::bezier);
    const auto back = splinekit::to_ppoly(c0);
    const auto bez = splinekit::to_ppoly(s.bezier_segments());
    double ymax = 0;
    for (const double v : y) ymax = std::max(ymax, std::fabs(v));
    for (double t = x.front(); t <= x.back(); t += 0.01) {
      const auto want = s(t), got = b(t), got0 = back(t), gotb = bez(t);
      for (std::size_t c = 0; c < cols; ++c) {
        // 1e-13 of the data: conversions add a few roundings of terms no larger than the
        // Bernstein points, which stay within a small multiple of max |y| for these data.
        EXPECT_NEAR(got[c], want[c], 1e-13 * ymax) << t;
        EXPECT_NEAR(got0[c], want[c], 1e-13 * ymax) << t;
        EXPECT_NEAR(gotb[c], want[c], 1e-13 * ymax) << t;
      }
    }
  }
}

}  // namespace
