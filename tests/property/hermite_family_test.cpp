// SPDX-License-Identifier: MIT
// Properties of the Hermite family on seeded random data: interpolation at every key, C1 by
// left/right derivative limits, KB loses C1 exactly where continuity != 0, the reductions
// KB(T=C=B=0) = Catmull-Rom and KB(C=B=0) = cardinal, centripetal near-duplicates finite.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <vector>

namespace {

constexpr unsigned base_seed = 20240611;

struct sample {
  std::vector<double> points, keys;
  std::size_t dim, n;
};

sample make_sample(std::mt19937& g, std::size_t dim) {
  std::uniform_int_distribution<std::size_t> count(2, 12);
  std::uniform_real_distribution<double> coord(-5, 5), step(0.25, 3);
  sample d{{}, {}, dim, count(g)};
  for (std::size_t i = 0; i < d.n * dim; ++i) d.points.push_back(coord(g));
  double u = coord(g);
  for (std::size_t i = 0; i <= d.n; ++i, u += step(g)) d.keys.push_back(u);
  return d;
}

// Right limit (value/derivative at a key) and left limit (end of the previous segment).
std::vector<double> left_limit(const splinekit::hermite_spline<double>& s, std::size_t k,
                               std::size_t m) {
  std::vector<double> out(s.dim());
  to_ppoly(s).eval_segment(k - 1, s.breakpoints()[k] - s.breakpoints()[k - 1], out, m);
  return out;
}

double scale_of(const std::vector<double>& v) {
  double m = 1;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Interpolation and C1 (or C0 only where `c1_at(k)` is false) of s through d's points.
// Tolerance: the cubic at the end of a segment is summed from 4 terms of size up to
// |P| + |m| h ~ 1e2 with h up to 3; 1e-12 relative to the derivative's scale is ~ 500 ulp.
template <class C1At>
void check(const splinekit::hermite_spline<double>& s, const sample& d, bool closed, C1At c1_at,
           unsigned seed) {
  const std::size_t nk = s.segments() + 1;
  ASSERT_EQ(nk, closed ? d.n + 1 : d.n);
  for (std::size_t k = 0; k < nk; ++k) {
    const std::size_t i = k % d.n;
    const auto v = s(s.breakpoints()[k]);
    // Exact at keys evaluated at s = 0 (every key but the last, which is the previous
    // segment's end: checked with the left limits below).
    if (k + 1 < nk) {
      for (std::size_t c = 0; c < d.dim; ++c)
        EXPECT_EQ(v[c], d.points[i * d.dim + c]) << "seed " << seed;
    }
    if (k == 0) continue;
    const auto lv = left_limit(s, k, 0);
    for (std::size_t c = 0; c < d.dim; ++c)
      EXPECT_NEAR(lv[c], d.points[i * d.dim + c], 1e-12 * scale_of(d.points)) << "seed " << seed;
    if (k + 1 == nk && !closed) continue;
    const auto ld = left_limit(s, k, 1);
    const auto rd = s.derivative(s.breakpoints()[k]);
    const double tol = 1e-12 * 100 * scale_of(rd);
    bool same = true;
    for (std::size_t c = 0; c < d.dim; ++c) same = same && std::abs(ld[c] - rd[c]) <= tol;
    if (c1_at(i)) {
      EXPECT_TRUE(same) << "C1 lost at key " << k << ", seed " << seed;
    }
  }
  if (closed) {  // the seam: derivative leaving key 0 equals the one arriving at key n
    const auto ld = left_limit(s, nk - 1, 1);
    const auto rd = s.derivative(s.breakpoints()[0]);
    if (c1_at(0)) {
      for (std::size_t c = 0; c < d.dim; ++c)
        EXPECT_NEAR(ld[c], rd[c], 1e-10 * scale_of(rd)) << "seed " << seed;
    }
  }
}

}  // namespace

TEST(hermite_family, every_family_interpolates_and_is_c1) {
  for (unsigned trial = 0; trial < 200; ++trial) {
    const unsigned seed = base_seed + trial;
    std::mt19937 g(seed);
    const std::size_t dim = 1 + trial % 3;
    auto d = make_sample(g, dim);
    const bool closed = trial % 2 == 1;
    std::vector<double> keys(d.keys.begin(),
                             d.keys.begin() + static_cast<std::ptrdiff_t>(closed ? d.n + 1 : d.n));
    const auto ends = static_cast<splinekit::end_rule>(trial % 2);  // reflect, duplicate
    std::uniform_real_distribution<double> tens(-1, 1);
    const auto always = [](std::size_t) { return true; };
    {
      std::vector<double> m(d.points.size());
      for (auto& x : m) x = tens(g) * 4;
      check(splinekit::hermite_spline<double>(d.points, m, dim, {keys, closed}), d, closed, always,
            seed);
    }
    check(splinekit::cardinal<double>(d.points, dim, tens(g),
                                      {.keys = keys, .ends = ends, .closed = closed}),
          d, closed, always, seed);
    for (double alpha : {0.0, 0.5, 1.0})
      check(splinekit::catmull_rom<double>(d.points, dim,
                                           {.alpha = alpha, .ends = ends, .closed = closed}),
            d, closed, always, seed);
    // KB with continuity zero at random keys only: C1 exactly there.
    std::vector<double> t(d.n), c(d.n), b(d.n);
    for (std::size_t k = 0; k < d.n; ++k) {
      t[k] = tens(g);
      b[k] = tens(g);
      c[k] = (g() % 2) ? 0.0 : 0.25 + 0.5 * std::abs(tens(g));
    }
    const auto kb = splinekit::kochanek_bartels<double>(
        d.points, dim, t, c, b, {.keys = keys, .ends = ends, .closed = closed});
    check(
        kb, d, closed, [&](std::size_t k) { return c[k] == 0.0; }, seed);
    // ...and loses it where c != 0 (unless both chords happen to vanish in the formula:
    // TD - TS = (1-T) C ((1+B) d- ... ) differs from 0 for generic random data).
    for (std::size_t k = 1; k + 1 < d.n; ++k) {
      if (c[k] == 0.0 || t[k] > 0.99) continue;
      const auto ld = left_limit(kb, k, 1);
      const auto rd = kb.derivative(kb.breakpoints()[k]);
      double diff = 0;
      for (std::size_t q = 0; q < dim; ++q) diff = std::max(diff, std::abs(ld[q] - rd[q]));
      EXPECT_GT(diff, 1e-9 * scale_of(rd)) << "KB kept C1 with c = " << c[k] << ", seed " << seed;
    }
  }
}

TEST(hermite_family, kb_reductions_hold_on_random_data) {
  for (unsigned trial = 0; trial < 100; ++trial) {
    const unsigned seed = base_seed + 1000 + trial;
    std::mt19937 g(seed);
    auto d = make_sample(g, 2);
    const bool closed = trial % 3 == 0;
    const auto ends = static_cast<splinekit::end_rule>(trial % 2);
    std::vector<double> keys(d.keys.begin(),
                             d.keys.begin() + static_cast<std::ptrdiff_t>(closed ? d.n + 1 : d.n));
    const double tension = std::uniform_real_distribution<double>(-1, 1)(g);
    const auto kb0 = splinekit::kochanek_bartels<double>(d.points, 2, 0.0, 0.0, 0.0,
                                                         {.ends = ends, .closed = closed});
    const auto cr = splinekit::catmull_rom<double>(d.points, 2, {.ends = ends, .closed = closed});
    const auto kbt = splinekit::kochanek_bartels<double>(
        d.points, 2, tension, 0.0, 0.0, {.keys = keys, .ends = ends, .closed = closed});
    const auto card = splinekit::cardinal<double>(d.points, 2, tension,
                                                  {.keys = keys, .ends = ends, .closed = closed});
    // Same formula up to the order of operations: a few ulp of |P| <= 10 per tangent.
    const auto kb0_p = to_ppoly(kb0), cr_p = to_ppoly(cr), kbt_p = to_ppoly(kbt),
               card_p = to_ppoly(card);
    ASSERT_EQ(kb0_p.coefficients().size(), cr_p.coefficients().size());
    ASSERT_EQ(kbt_p.coefficients().size(), card_p.coefficients().size());
    for (std::size_t i = 0; i < kb0_p.coefficients().size(); ++i) {
      EXPECT_NEAR(kb0_p.coefficients()[i], cr_p.coefficients()[i], 1e-13) << "seed " << seed;
      EXPECT_NEAR(kbt_p.coefficients()[i], card_p.coefficients()[i], 1e-12) << "seed " << seed;
    }
  }
}

TEST(hermite_family, centripetal_near_duplicates_are_finite) {
  for (unsigned trial = 0; trial < 100; ++trial) {
    const unsigned seed = base_seed + 2000 + trial;
    std::mt19937 g(seed);
    auto d = make_sample(g, 2);
    if (d.n < 3) continue;
    // Move point 1 to within 1e-7..1e-13 of point 0 (relative to |P| ~ 5).
    const double eps = std::pow(10.0, -7.0 - static_cast<double>(trial % 7));
    d.points[2] = d.points[0] + eps;
    d.points[3] = d.points[1] - eps;
    const auto s = splinekit::catmull_rom<double>(d.points, 2, {.alpha = 0.5});
    const auto dom = s.domain();
    for (int i = 0; i <= 200; ++i) {
      const double u = i == 200 ? dom.hi : dom.lo + (dom.hi - dom.lo) * i / 200.0;
      for (double v : s(u)) ASSERT_TRUE(std::isfinite(v)) << "seed " << seed;
      for (double v : s.derivative(u)) ASSERT_TRUE(std::isfinite(v)) << "seed " << seed;
    }
    // Centripetal: the short segment stays near its two end points (no loop out to the
    // neighbours): within 2 * eps * sqrt(2) of P0 plus rounding.
    const double h = s.breakpoints()[1];
    for (int i = 0; i <= 20; ++i) {
      const auto v = s(h * i / 20.0);
      EXPECT_LE(std::hypot(v[0] - d.points[0], v[1] - d.points[1]), 4 * eps + 1e-14)
          << "seed " << seed;
    }
  }
}
