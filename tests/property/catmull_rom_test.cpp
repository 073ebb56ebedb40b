// SPDX-License-Identifier: MIT
// Issue 3: centripetal Catmull–Rom (alpha = 1/2) has no cusps or self-intersections within a
// segment (Yuksel, Schaefer & Keyser, CAD 43 (2011), theorem 2). Checked on 1000 seeded
// random four-point configurations with point scales spread over four decades, on the middle
// segment P1 -> P2 (the one with real neighbours on both sides): self_intersections finds no
// crossing, and the tangent never turns back. Uniform Catmull–Rom (alpha = 0) on the same
// configurations does loop and turn back, so both checks can fail.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/intersect.hpp>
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
