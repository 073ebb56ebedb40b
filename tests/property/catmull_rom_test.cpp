// SPDX-License-Identifier: MIT
// Issue 3: centripetal Catmull–Rom (alpha = 1/2) has no cusps or self-intersections within a
// segment (Yuksel, Schaefer & Keyser, CAD 43 (2011), theorem 2). Checked on 1000 seeded
// random four-point configurations with point scales spread over four decades, on the middle
// segment P1 -> P2 (the one with real neighbours on both sides): self_intersections finds no
// crossing, and the tangent never turns back. Uniform Catmull–Rom (alpha = 0) on the same
// configurations does loop and turn back, so both checks can fail.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/intersect.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace sk = splinekit;

namespace {

// The middle segment of a four-point Catmull–Rom curve as a ppoly of its own.
sk::ppoly<double> middle_segment(const sk::hermite_spline<double>& s) {
  const auto& p = to_ppoly(s);
  const auto x = p.breakpoints();
  std::vector<double> c;
  for (std::size_t j = 0; j < 4; ++j)
    for (std::size_t k = 0; k < 2; ++k) c.push_back(p.coefficient(1, j, k));
  return sk::ppoly<double>({x[1], x[2]}, c, 4, 2);
}

// Largest angle between the tangents at consecutive parameters of 1000 equal steps. A cusp
// (the tangent reverses) gives ~pi across it; a smooth segment turns far less per step.
double largest_turn(const sk::ppoly<double>& m) {
  const auto d = m.domain();
  double worst = 0;
  std::vector<double> prev;
  for (int i = 0; i <= 1000; ++i) {
    const auto v = m.derivative(std::min(d.hi, d.lo + (d.hi - d.lo) * i / 1000.0));
    if (!prev.empty())
      worst = std::max(worst, std::abs(std::atan2(prev[0] * v[1] - prev[1] * v[0],
                                                  prev[0] * v[0] + prev[1] * v[1])));
    prev = v;
  }
  return worst;
}

struct tally {
  int loops = 0, turns_back = 0;
};

// Turning by more than this in one 1/1000 step is taken as turning back. Measured on these
// seeds: centripetal at most 1.72 rad, uniform up to 3.09 (20 configurations above 2.5).
constexpr double turn_back = 2.5;

tally run(double alpha, bool expect_clean) {
  tally t;
  for (unsigned seed = 1; seed <= 1000; ++seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> x(-1, 1), decade(-3, 1);
    std::vector<double> p;
    for (int i = 0; i < 4; ++i) {
      const double s = std::pow(10.0, decade(g));
      p.push_back(x(g) * s);
      p.push_back(x(g) * s);
    }
    sk::catmull_rom_options<double> o;
    o.alpha = alpha;
    const auto m = middle_segment(sk::catmull_rom<double>(p, 2, o));
    // Tolerance 1e-12 of the configuration's scale (<= 10 * sqrt 2): a crossing of any
    // visible size is reported; the hull subdivision is exhaustive.
    const auto hits = sk::self_intersections(m, 1e-12);
    const double turn = largest_turn(m);
    if (!hits.empty()) ++t.loops;
    if (turn > turn_back) ++t.turns_back;
    if (expect_clean) {
      EXPECT_TRUE(hits.empty()) << "seed " << seed
                                << ": segment crosses itself at u = " << hits[0].u_a << ", "
                                << hits[0].u_b;
      EXPECT_LE(turn, turn_back) << "seed " << seed << ": the tangent turns back";
    }
  }
  return t;
}

}  // namespace

TEST(catmull_rom_property, centripetal_segments_have_no_loops_or_cusps) {
  const auto t = run(0.5, true);
  EXPECT_EQ(t.loops, 0);
  EXPECT_EQ(t.turns_back, 0);
}

TEST(catmull_rom_property, uniform_segments_do_loop_on_the_same_configurations) {
  // Not a guarantee of the library: it shows that the checks above can fail.
  const auto t = run(0.0, false);
  EXPECT_GE(t.loops, 20);  // measured: 36 of 1000
  EXPECT_GE(t.turns_back, 1);
}

// Accuracy whatever the chord ratios (issue 12): each segment of a Catmull–Rom spline with
// alpha > 0 against the Barry–Goldman pyramid evaluated exactly in rationals. The reference
// keys are the exact sums of the parameter steps |P_{k+1} - P_k|^alpha (each step a double,
// taken as exact); each segment is compared at the local fractions f = 0, 1/8, ..., 1.
// Random 2-D points with some chords shortened to 1e-3..1e-9 of the others (a key close to its
// neighbour, which cumulative keys hold only to eps * key / step), fixed seeds. The error must
// stay within a few ulps of max|P|.
TEST(catmull_rom_property, segments_match_the_exact_pyramid_whatever_the_chord_ratios) {
  using splinekit::rational;
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 5 + static_cast<std::size_t>(trial % 4);
    std::vector<double> p(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      p[2 * i] = unit(rng) + 2;  // away from 0, so that keys and points carry a scale
      p[2 * i + 1] = unit(rng);
    }
    // Shorten one or two chords by factors from 1e-3 to 1e-9 (P_i moves next to P_{i-1}).
    const int shortened = 1 + trial % 2;
    for (int s = 0; s < shortened; ++s) {
      const std::size_t i = 1 + static_cast<std::size_t>(rng() % (n - 1));
      const double f = std::pow(10.0, -3.0 - 6.0 * (unit(rng) + 1) / 2);
      p[2 * i] = p[2 * i - 2] + f * unit(rng);
      p[2 * i + 1] = p[2 * i - 1] + f * unit(rng);
    }
    const double alpha = trial % 3 == 0 ? 1.0 : trial % 3 == 1 ? 0.5 : 0.3;
    const auto s = splinekit::catmull_rom<double>(p, 2, {.alpha = alpha});
    double big = 0;
    for (const double v : p) big = std::max(big, std::abs(v));
    std::vector<rational> key{rational(0)};
    for (std::size_t i = 1; i < n; ++i) {
      const double d = std::hypot(p[2 * i] - p[2 * i - 2], p[2 * i + 1] - p[2 * i - 1]);
      key.push_back(key.back() + rational::from_double(std::pow(d, alpha)));
    }
    const auto keys = s.breakpoints();
    for (std::size_t k = 1; k + 2 < n; ++k) {  // interior segments: all four points are data
      const rational* t = &key[k - 1];
      for (int f = 0; f <= 8; ++f) {
        const double u = f == 8 ? keys[k + 1] : keys[k] + (keys[k + 1] - keys[k]) * f / 8.0;
        const auto got = s(u);
        const rational x = t[1] + (t[2] - t[1]) * rational(f) / rational(8);
        for (std::size_t c = 0; c < 2; ++c) {
          std::array<rational, 4> P;
          for (std::size_t j = 0; j < 4; ++j) P[j] = rational::from_double(p[2 * (k - 1 + j) + c]);
          const auto lerp = [&](const rational& a, const rational& b, std::size_t i0,
                                std::size_t i1) {
            return ((t[i1] - x) * a + (x - t[i0]) * b) / (t[i1] - t[i0]);
          };
          const rational a1 = lerp(P[0], P[1], 0, 1), a2 = lerp(P[1], P[2], 1, 2),
                         a3 = lerp(P[2], P[3], 2, 3);
          const rational b1 = lerp(a1, a2, 0, 2), b2 = lerp(a2, a3, 1, 3);
          const double want = static_cast<double>(lerp(b1, b2, 1, 2));
          const double ulps = std::abs(got[c] - want) / (eps * big);
          worst = std::max(worst, ulps);
          EXPECT_LE(ulps, 8.0) << "trial " << trial << " alpha " << alpha << " segment " << k
                               << " f " << f << "/8: " << got[c] << " vs exact " << want;
        }
      }
    }
  }
  RecordProperty("worst_ulps_of_max_abs_p", std::to_string(worst));
}
