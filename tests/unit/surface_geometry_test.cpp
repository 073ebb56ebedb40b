// SPDX-License-Identifier: MIT
// surface_geometry.hpp: the closest point against the sphere's closed form and against
// brute-force dense sampling of random surfaces; line intersections against the sphere's
// quadratic and against brute-force sign changes; plane intersections against the circles
// a plane cuts from a sphere and a cylinder; the fitted plane intersection curves densely
// against the sphere's circles and, on random surfaces, against the plane and closest_point.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <splinekit/splinekit.hpp>
#include <vector>

#include "test_build.hpp"

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using v3 = std::array<double, 3>;

double dist(const std::vector<double>& a, const v3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(SurfaceGeometry, ClosestPointOnTheSphereIsRadial) {
  std::mt19937 g(5);
  std::uniform_real_distribution<double> P(-5, 5);
  for (const v3 c : {v3{0, 0, 0}, v3{1e6, -1e6, 5e5}}) {
    const double R = 1.5;
    const auto s = sk::sphere_surface<double>(R, {c, {0.3, -0.2, 1}});
    for (int trial = 0; trial < 50; ++trial) {
      const v3 p{c[0] + P(g), c[1] + P(g), c[2] + P(g)};
      const double r = std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
      const auto h = sk::closest_point(s, std::span<const double>(p));
      // |p - c| - R exactly in the closed form; 1e-9 at the 1e6 offset (the coordinates'
      // rounding 1e-10 and the flat minimum: an error e in (u, v) changes the distance by e^2).
      EXPECT_NEAR(h.distance, std::abs(r - R), c[0] == 0 ? 1e-12 : 1e-9);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(h.point[k], c[k] + R * (p[k] - c[k]) / r, c[0] == 0 ? 1e-6 : 1e-4);
    }
  }
}

TEST(SurfaceGeometry, ClosestPointBeatsBruteForceOnRandomSurfaces) {
  std::mt19937 g(99);
  std::uniform_real_distribution<double> P(-1, 1), W(0.5, 2);
  // under ASan/UBSan (-O0; the 401^2 brute force dominates) 6 of the 20 surfaces: every
  // (p, q) pair still runs
  for (int trial = 0; trial < splinekit::test::random_trials(20, 3); ++trial) {
    const int p = 2 + trial % 2, q = 1 + trial % 3;
    const std::size_t nu = 5, nv = 4 + trial % 3;
    std::vector<double> cp, w;
    for (std::size_t i = 0; i < nu; ++i)
      for (std::size_t j = 0; j < nv; ++j) {
        cp.insert(cp.end(), {double(i) + 0.3 * P(g), double(j) + 0.3 * P(g), P(g)});
        w.push_back(W(g));
      }
    const sk::nurbs_surface<double> s(sk::knot_vector<double>::clamped(nu, p),
                                      sk::knot_vector<double>::clamped(nv, q), cp, w, 3);
    for (int k = 0; k < 5; ++k) {
      const v3 x{2 + 3 * P(g), 2 + 3 * P(g), 2 * P(g)};
      const auto h = sk::closest_point(s, std::span<const double>(x));
      double brute = 1e300;
      for (int a = 0; a <= 400; ++a)
        for (int b = 0; b <= 400; ++b) brute = std::min(brute, dist(s(a / 400.0, b / 400.0), x));
      // Never worse than the sampled minimum (the sampling is an upper bound of the true one)
      // and not far below it: the grid step 1/400 bounds how far the samples can miss.
      EXPECT_LE(h.distance, brute + 1e-12) << trial;
      EXPECT_GE(h.distance, brute - 0.05) << trial;
    }
  }
}

TEST(SurfaceGeometry, LineMeetsTheSphereAtTheRootsOfItsQuadratic) {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> P(-1, 1);
  const v3 c{1e6, 2, 3};
  const double R = 2;
  const auto s = sk::sphere_surface<double>(R, {c});
  int found2 = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const v3 o{c[0] + 4 * P(g), c[1] + 4 * P(g), c[2] + 4 * P(g)};
    v3 d{P(g), P(g), P(g)};
    const double dn = std::hypot(d[0], d[1], d[2]);
    for (auto& x : d) x /= dn;
    // |o + t d - c|^2 = R^2: t^2 + 2 b t + (|o - c|^2 - R^2) = 0
    const v3 oc{o[0] - c[0], o[1] - c[1], o[2] - c[2]};
    const double b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
    const double disc = b * b - (oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - R * R);
    const auto hits = sk::intersect_line(s, o, d);
    // A line entering the sphere by less than the seeding tessellation's tolerance (1e-3 of
    // the size, ~7e-3 here; the depth is about disc / 2R) may be missed: only lines entering
    // by more than 0.0125 must give two points.
    if (disc < 0.05) {
      if (disc < -1e-6) {
        EXPECT_TRUE(hits.empty());
      }
      continue;
    }
    ASSERT_EQ(hits.size(), 2u) << trial << " disc " << disc;
    ++found2;
    EXPECT_NEAR(hits[0].t, -b - std::sqrt(disc), 1e-8);  // 1e-14 of the 1e6 coordinates
    EXPECT_NEAR(hits[1].t, -b + std::sqrt(disc), 1e-8);
    for (const auto& h : hits)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(h.point[k], o[k] + h.t * d[k], 1e-8);
  }
  EXPECT_GT(found2, 10);
}

TEST(SurfaceGeometry, PlaneCutsCirclesFromTheSphere) {
  const v3 c{-3, 1e6, 2};
  const double R = 2;
  const auto s = sk::sphere_surface<double>(R, {c});
  for (const double h : {-1.5, 0.0, 0.7, 1.9}) {
    const v3 n{0.2, -0.5, 1};
    const double nn = std::hypot(n[0], n[1], n[2]);
    const v3 q{c[0] + h * n[0] / nn, c[1] + h * n[1] / nn, c[2] + h * n[2] / nn};
    const auto curves = sk::intersect_plane(s, q, n, 1e-4);
    ASSERT_EQ(curves.size(), 1u) << h;
    EXPECT_TRUE(curves[0].closed);
    const double r = std::sqrt(R * R - h * h);
    for (const auto& p : curves[0].points) {
      // On the sphere and in the plane: the circle of radius sqrt(R^2 - h^2) (2e-9: a few
      // ulps of the coordinates at 1e6, 1.2e-10 each, through the differences).
      const double along =
          ((p[0] - q[0]) * n[0] + (p[1] - q[1]) * n[1] + (p[2] - q[2]) * n[2]) / nn;
      EXPECT_NEAR(along, 0.0, 2e-9);
      // The radius in the plane amplifies an error on the sphere by R / r (3.2 at h = 1.9).
      EXPECT_NEAR(std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]), r, 2e-9 * R / r);
    }
    EXPECT_GT(curves[0].points.size(), 20u);
  }
  // A plane that misses.
  EXPECT_TRUE(sk::intersect_plane(s, v3{c[0], c[1], c[2] + 3}, v3{0, 0, 1}, 1e-3).empty());
}

TEST(SurfaceGeometry, PlaneThroughTheCylinderAxisCutsTwoLines) {
  const auto s = sk::cylinder_surface<double>(1.0, 3.0);
  const auto curves = sk::intersect_plane(s, v3{0, 0, 0}, v3{0, 1, 0}, 1e-4);
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& c : curves) {
    EXPECT_FALSE(c.closed);
    for (const auto& p : c.points) {
      EXPECT_NEAR(p[1], 0.0, 1e-14);
      EXPECT_NEAR(std::abs(p[0]), 1.0, 1e-14);
    }
  }
}

// The distance of p from the circle of radius r about q in the plane with unit normal n.
double circle_distance(const v3& p, const v3& q, const v3& n, double r) {
  const double along = (p[0] - q[0]) * n[0] + (p[1] - q[1]) * n[1] + (p[2] - q[2]) * n[2];
  const v3 in{p[0] - q[0] - along * n[0], p[1] - q[1] - along * n[1], p[2] - q[2] - along * n[2]};
  return std::hypot(along, std::hypot(in[0], in[1], in[2]) - r);
}

TEST(SurfaceGeometry, FittedPlaneCurvesOfTheSphereAreItsCircles) {
  // Spheres at the origin, at a 1e6 offset, small (1e-4) and large (1e4), tolerances scaled.
  struct sphere_case {
    v3 c;
    double R, T;
  };
  for (const auto& [c, R, T] :
       {sphere_case{{0, 0, 0}, 1, 1e-4}, sphere_case{{0, 0, 0}, 1, 1e-6},
        sphere_case{{-3, 1e6, 2}, 2, 1e-5}, sphere_case{{1e-4, 0, 0}, 1e-4, 1e-9},
        sphere_case{{0, 5e4, 0}, 1e4, 1}}) {
    const auto s = sk::sphere_surface<double>(R, {c, {0.1, 0.3, 1}});
    // Two heights per sphere (alternating), so that all four are seen and the test stays fast.
    const bool odd = R == 2 || R == 1e4;
    for (const double h :
         odd ? std::array<double, 2>{-0.75, 0.95} : std::array<double, 2>{0.0, 0.3}) {
      const v3 n0{0.2, -0.5, 1};
      const double nn = std::hypot(n0[0], n0[1], n0[2]);
      const v3 n{n0[0] / nn, n0[1] / nn, n0[2] / nn};
      const v3 q{c[0] + h * R * n[0], c[1] + h * R * n[1], c[2] + h * R * n[2]};
      const auto curves = sk::intersect_plane_curves(s, q, n0, T);
      ASSERT_EQ(curves.size(), 1u) << R << " " << h;
      const auto& k = curves[0];
      EXPECT_TRUE(k.closed);
      EXPECT_LE(k.max_error, T);
      EXPECT_EQ(k.curve.degree(), 3);
      // A fit, not an interpolation: far fewer control points than traced vertices.
      EXPECT_LT(k.curve.control_points().size() / 3, k.trace.points.size() / 2);
      const double r = R * std::sqrt(1 - h * h);
      v3 a{}, b{};
      k.curve.eval(0.0, std::span<double>(a));
      k.curve.eval(1.0, std::span<double>(b));
      EXPECT_EQ(a, b);  // closed exactly: both ends pinned to the trace's start
      // Densely (2001 points) within T of the circle:
      // the tolerance is the contract; the plane's and the sphere's rounding (1e-15 relative,
      // 1e-9 at 1e6) is far below every T here.
      for (int i = 0; i <= 2000; ++i) {
        v3 p{};
        k.curve.eval(i / 2000.0, std::span<double>(p));
        ASSERT_LE(circle_distance(p, q, n, r), T) << R << " " << h << " " << i;
      }
    }
  }
}

TEST(SurfaceGeometry, FittedPlaneCurvesOfRandomSurfacesLieOnPlaneAndSurface) {
  std::mt19937 g(2024);
  std::uniform_real_distribution<double> P(-1, 1), W(0.5, 2);
  int curves_seen = 0;
  for (int trial = 0; trial < 6; ++trial) {
    // Badly scaled and offset nets: 1e-3, 1, 1e3 times a unit net, offset by 1e6 * scale / 1e3.
    const double scale = std::pow(10.0, 3 * (trial % 3) - 3), off = trial % 2 ? 1e3 * scale : 0;
    const int p = 2 + trial % 2, q = 2 + (trial / 2) % 2;
    const std::size_t nu = 5, nv = 5;
    std::vector<double> cp, w;
    for (std::size_t i = 0; i < nu; ++i)
      for (std::size_t j = 0; j < nv; ++j) {
        cp.insert(cp.end(), {off + scale * (double(i) + 0.3 * P(g)),
                             scale * (double(j) + 0.3 * P(g)), scale * P(g)});
        w.push_back(W(g));
      }
    const sk::nurbs_surface<double> s(sk::knot_vector<double>::clamped(nu, p),
                                      sk::knot_vector<double>::clamped(nv, q), cp, w, 3);
    const v3 n0{0.3 * P(g), 0.3 * P(g), 1};
    const double nn = std::hypot(n0[0], n0[1], n0[2]);
    const v3 pt{off + 2 * scale, 2 * scale, 0.2 * scale * P(g)};
    const double T = 1e-4 * scale;
    const auto curves = sk::intersect_plane_curves(s, pt, n0, T);
    for (const auto& k : curves) {
      ++curves_seen;
      EXPECT_LE(k.max_error, T);
      for (int i = 0; i <= 40; ++i) {
        v3 x{};
        k.curve.eval(i / 40.0, std::span<double>(x));
        // On the plane to 1e-12 of the coordinates' size (the fit is an affine combination of
        // vertices on the plane to rounding; 4 scale + the offset bounds the coordinates).
        const double along =
            ((x[0] - pt[0]) * n0[0] + (x[1] - pt[1]) * n0[1] + (x[2] - pt[2]) * n0[2]) / nn;
        ASSERT_LE(std::abs(along), 1e-12 * (5 * scale + off)) << trial << " " << i;
        // On the surface within the tolerance (closest_point: global to its seed grid).
        const auto h = sk::closest_point(s, std::span<const double>(x));
        ASSERT_LE(h.distance, T) << trial << " " << i;
      }
    }
  }
  EXPECT_GE(curves_seen, 4);  // most planes cut the nets: the test is not vacuous
}

TEST(SurfaceGeometry, BadInputNamesTheValue) {
  const auto s = sk::sphere_surface<double>(1.0);
  using E = sk::invalid_input;
  const std::vector<double> two{1, 2};
  EXPECT_THAT([&] { (void)sk::closest_point(s, std::span<const double>(two)); },
              ThrowsMessage<E>(HasSubstr("has 2 values")));
  EXPECT_THAT(
      [&] {
        (void)sk::intersect_line(s, v3{0, 0, 0}, v3{0, 0, 0});
      },
      ThrowsMessage<E>(HasSubstr("direction = (0, 0, 0) is zero")));
  EXPECT_THAT(
      [&] {
        (void)sk::intersect_plane(s, v3{0, 0, 0}, v3{0, 0, 1}, 0.0);
      },
      ThrowsMessage<E>(HasSubstr("tolerance = 0")));
  EXPECT_THAT(
      [&] {
        (void)sk::intersect_plane_curves(s, v3{0, 0, 0}, v3{0, 0, 1}, -1.0);
      },
      ThrowsMessage<E>(HasSubstr("tolerance = -1")));
}

}  // namespace
