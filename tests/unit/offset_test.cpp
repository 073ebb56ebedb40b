// SPDX-License-Identifier: MIT
// offset.hpp: offsets of exact arcs against the closed form (a circle of radius R - d), and of
// random curves: the distance to the base curve is |d| within the tolerance, checked by the
// library's closest_point and independently by a dense polyline of the base curve.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Offset, ArcsGiveCirclesOfRadiusRMinusD) {
  for (double tol : {1e-3, 1e-6, 1e-9})
    for (double d : {-1.0, 0.5, 1.9})
      for (double sweep : {45.0, 270.0, 360.0}) {
        const double r = 2;
        const auto c =
            sk::circular_arc<double>({1e6, 3}, r, 20, 20 + sweep, sk::angle_unit::degrees);
        const auto o = sk::offset(c, d, tol);
        EXPECT_LE(o.error, tol);
        double worst = 0;
        for (int i = 0; i <= 20000; ++i) {  // 20,000 samples: denser than the fit's 32 per span
          const auto p = o.curve(i / 20000.0);
          worst = std::max(worst, std::fabs(std::hypot(p[0] - 1e6, p[1] - 3) - (r - d)));
        }
        // |p - center| - (R - d) is the distance to the exact offset circle; 1e6 eps rounding
        EXPECT_LE(worst, tol + 1e6 * 1e-15) << tol << " " << d << " " << sweep;
      }
}

TEST(Offset, ClockwiseArcOffsetsOutward) {
  const auto c = sk::circular_arc<double>({0, 0}, 1.0, 90, -90, sk::angle_unit::degrees);
  const auto o = sk::offset(c, 0.5, 1e-8);
  for (int i = 0; i <= 100; ++i) {
    const auto p = o.curve(i / 100.0);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 1.5, 1e-8);
  }
}

// the distance from q to a dense polyline of the base curve
double polyline_distance(const std::vector<std::array<double, 2>>& line,
                         std::span<const double> q) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double ax = line[i][0], ay = line[i][1], bx = line[i + 1][0] - ax,
                 by = line[i + 1][1] - ay;
    double t = ((q[0] - ax) * bx + (q[1] - ay) * by) / (bx * bx + by * by);
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(q[0] - ax - t * bx, q[1] - ay - t * by));
  }
  return best;
}

TEST(Offset, RandomCurvesStayAtTheDistance) {
  std::mt19937_64 g(4242);
  std::uniform_real_distribution<double> f(-1, 1);
  for (int trial = 0; trial < 24; ++trial) {
    // a gentle random cubic: points along x with y jitter, scaled and offset far away
    const double scale = std::pow(10.0, (trial % 3 - 1) * 8.0);  // 1e-8, 1, 1e8
    const double off = trial % 2 == 0 ? 0.0 : 1e6 * scale;
    const std::size_t n = 5 + static_cast<std::size_t>(trial % 4);
    std::vector<double> cp;
    for (std::size_t i = 0; i < n; ++i) {
      cp.push_back(off + scale * (static_cast<double>(i) + 0.3 * f(g)));
      cp.push_back(off + scale * 0.6 * f(g));
    }
    const sk::bspline<double> s(sk::knot_vector<double>::clamped(n, 3, 0, 1), cp, 2);
    // the smallest radius of curvature by dense sampling; offset at 40 % of it
    double rmin = 1e300;
    for (int i = 0; i <= 4000; ++i) {
      const auto d1 = s.derivative(i / 4000.0, 1), d2 = s.derivative(i / 4000.0, 2);
      const double sp = std::hypot(d1[0], d1[1]);
      rmin = std::min(rmin, sp * sp * sp / std::fabs(d1[0] * d2[1] - d1[1] * d2[0]));
    }
    const double d = (trial % 2 == 0 ? 0.4 : -0.4) * std::min(rmin, scale);
    const double tol = 1e-6 * scale;
    const auto o = sk::offset(s, d, tol);
    ASSERT_LE(o.error, tol);
    std::vector<std::array<double, 2>> line;
    double chord = 0;
    for (int i = 0; i <= 20000; ++i) {
      const auto p = s(i / 20000.0);
      line.push_back({p[0], p[1]});
      if (i > 0)
        chord = std::max(
            chord, std::hypot(p[0] - line[line.size() - 2][0], p[1] - line[line.size() - 2][1]));
    }
    // rounding at the 1e6 offset: 1e6 scale eps; the polyline's sagitta chord^2 / (8 rmin)
    const double slack = 1e6 * scale * 4e-16, sagitta = chord * chord / (8 * rmin);
    for (int i = 0; i <= 199; ++i) {
      const auto q = o.curve(i / 199.0);
      const auto cpt = sk::closest_point(s, std::span<const double>(q));
      ASSERT_NEAR(cpt.distance, std::fabs(d), tol + slack) << trial << " " << i;
      ASSERT_NEAR(polyline_distance(line, q), std::fabs(d), tol + slack + sagitta)
          << trial << " " << i;
    }
  }
}

TEST(Offset, HighCurvatureGetsShorterSpans) {
  // a tight turn: the spans of the fit are shortest where the curvature is highest
  const sk::bspline<double> s(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1},
                              {0, 0, 4, 0, 4.2, 0.5, 0, 1, 4, 1.2}, 2);
  const auto curvature = [&](double u) {
    const auto d1 = s.derivative(u, 1), d2 = s.derivative(u, 2);
    return std::fabs(d1[0] * d2[1] - d1[1] * d2[0]) / std::pow(std::hypot(d1[0], d1[1]), 3);
  };
  double umax = 0, umin = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double u = i / 1000.0;
    if (curvature(u) > curvature(umax)) umax = u;
    if (curvature(u) < curvature(umin)) umin = u;
  }
  const auto o = sk::offset(s, -0.02, 1e-7);  // the tightest radius is 0.0476
  const auto bp = o.curve.breakpoints();
  const auto span_at = [&](double u) {
    for (std::size_t i = 0; i + 1 < bp.size(); ++i)
      if (bp[i] <= u && u <= bp[i + 1]) return bp[i + 1] - bp[i];
    return 0.0;
  };
  EXPECT_LT(4 * span_at(umax), span_at(umin)) << umax << " " << umin;
  EXPECT_LE(o.error, 1e-7);
}

TEST(Offset, RefusesADistanceBeyondTheRadiusOfCurvature) {
  const auto c = sk::circular_arc<double>({0, 0}, 2.0, 0, 90, sk::angle_unit::degrees);
  EXPECT_THAT([&] { (void)sk::offset(c, 2.5, 1e-6); },
              ThrowsMessage<sk::invalid_input>(
                  HasSubstr("distance = 2.5 exceeds the radius of curvature")));
  EXPECT_THAT([&] { (void)sk::offset(c, 2.5, 1e-6); },
              ThrowsMessage<sk::invalid_input>(HasSubstr(" at u = 0 (the offset folds back")));
  EXPECT_THAT([&] { (void)sk::offset(c, 0.5, 0.0); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("tolerance = 0")));
  const sk::bspline<double> s3(1, {0, 0, 1, 1}, {0, 0, 0, 1, 1, 1}, 3);
  EXPECT_THAT([&] { (void)sk::offset(s3, 0.5, 1e-3); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("3-D")));
}

}  // namespace
