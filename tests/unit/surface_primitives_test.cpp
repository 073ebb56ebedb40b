// SPDX-License-Identifier: MIT
// surface_primitives.hpp: the exact primitives against their implicit equations (sphere,
// cylinder, cone, torus) on dense (u, v) grids including poles and seams, far from the
// origin and badly scaled; revolution of a segment = cylinder/cone; extrusion, ruled and
// skinned surfaces against their curves (iso lines); the messages of degenerate input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using v3 = std::array<double, 3>;

double dot(const v3& a, const v3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
v3 sub(const std::vector<double>& a, const v3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
v3 unit(const v3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// Visits a (n+1) x (n+1) grid of the domain, ends (poles, seams) included.
template <class S, class F>
void on_grid(const S& s, int n, F f) {
  const auto du = s.domain_u(), dv = s.domain_v();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = i == n ? du.hi : du.lo + (du.hi - du.lo) * i / n;
      const double v = j == n ? dv.hi : dv.lo + (dv.hi - dv.lo) * j / n;
      f(u, v, s(u, v));
    }
}

struct placement {
  v3 center, axis;
};
// Near the origin, far from it (1e6) and badly scaled axes.
const placement placements[] = {{{0, 0, 0}, {0, 0, 1}},
                                {{1e6, -2e6, 3e6}, {1, 2, -0.5}},
                                {{-3.5, 0.25, 7}, {1e-8, 0, 1}},
                                {{2, 2, 2}, {-1, -1, -1}}};

TEST(SurfacePrimitives, SpherePointsAtRadiusToTheUlp) {
  for (const double R : {1.0, 1e-8, 3.7, 1e8})
    for (const auto& pl : placements) {
      const auto s = sk::sphere_surface<double>(R, {pl.center, pl.axis});
      const v3 a = unit(pl.axis);
      // 1e-15 relative for the radius about the centre when the centre is 0; away from the
      // origin the coordinates themselves carry rounding of ulp(|centre|), so the bound is
      // 1e-15 of (R + |centre|) there.
      const double scale = R + std::sqrt(dot(pl.center, pl.center));
      double worst = 0;
      on_grid(s, 64, [&](double u, double v, const std::vector<double>& p) {
        const v3 d = sub(p, pl.center);
        worst = std::max(worst, std::abs(std::sqrt(dot(d, d)) - R) / scale);
        if (v == 0.0) {
          EXPECT_NEAR(dot(d, a), -R, 1e-15 * scale) << u;
        }
        if (v == 1.0) {
          EXPECT_NEAR(dot(d, a), R, 1e-15 * scale) << u;
        }
      });
      // An oblique axis is itself rounded (1 ulp per component of the unit vector), which
      // the frame passes on to every control point: 1.5e-15 there.
      const bool aligned = pl.axis[0] == 0 && pl.axis[1] == 0;
      EXPECT_LE(worst, aligned ? 1e-15 : 1.5e-15) << "R = " << R << " centre " << pl.center[0];
    }
}

TEST(SurfacePrimitives, SphereDegreesAndExactWeights) {
  const auto s = sk::sphere_surface<double>(2.0);
  EXPECT_EQ(s.degree_u(), 2);
  EXPECT_EQ(s.degree_v(), 2);
  EXPECT_EQ(s.size_u(), 9u);
  EXPECT_EQ(s.size_v(), 5u);
  // The equator u = 1/8 is at 45 degrees from x about z: (sqrt2, sqrt2, 0).
  const auto p = s(0.125, 0.5);
  EXPECT_NEAR(p[0], std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p[1], std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p[2], 0.0, 1e-15);
  // The seam closes exactly.
  for (double v : {0.1, 0.3, 0.77}) EXPECT_EQ(s(0.0, v), s(1.0, v));
}

TEST(SurfacePrimitives, CylinderConeTorusOnTheirImplicitEquations) {
  for (const auto& pl : placements) {
    const v3 a = unit(pl.axis);
    const double scale = 5 + std::sqrt(dot(pl.center, pl.center));
    // radial distance and height along the axis of p
    auto rh = [&](const std::vector<double>& p) {
      const v3 d = sub(p, pl.center);
      const double h = dot(d, a);
      const v3 r{d[0] - h * a[0], d[1] - h * a[1], d[2] - h * a[2]};
      return std::pair{std::sqrt(dot(r, r)), h};
    };
    // 4e-15 of the size: a handful of roundings in the rational evaluation and the distance.
    const double tol = 4e-15 * scale;
    const auto cyl = sk::cylinder_surface<double>(1.5, 4.0, {pl.center, pl.axis});
    on_grid(cyl, 40, [&](double, double v, const std::vector<double>& p) {
      const auto [r, h] = rh(p);
      EXPECT_NEAR(r, 1.5, tol);
      EXPECT_NEAR(h, 4.0 * v, tol);
    });
    const auto cone = sk::cone_surface<double>(2.0, 3.0, {pl.center, pl.axis});
    on_grid(cone, 40, [&](double, double, const std::vector<double>& p) {
      const auto [r, h] = rh(p);
      EXPECT_NEAR(r, 2.0 * (1 - h / 3.0), tol);  // r = R (1 - h / H)
    });
    const auto frustum =
        sk::cone_surface<double>(2.0, 3.0, {pl.center, pl.axis}, 2 * std::numbers::pi, 0.5);
    on_grid(frustum, 40, [&](double, double v, const std::vector<double>& p) {
      const auto [r, h] = rh(p);
      EXPECT_NEAR(r, 2.0 + (0.5 - 2.0) * v, tol);
      EXPECT_NEAR(h, 3.0 * v, tol);
    });
    const auto tor = sk::torus_surface<double>(3.0, 1.0, {pl.center, pl.axis});
    on_grid(tor, 48, [&](double, double, const std::vector<double>& p) {
      const auto [r, h] = rh(p);
      EXPECT_NEAR(std::hypot(r - 3.0, h), 1.0, tol);  // (r - R)^2 + h^2 = r0^2
    });
  }
}

TEST(SurfacePrimitives, PartialSweepsEndAtTheirAngle) {
  for (const double angle : {0.3, std::numbers::pi / 2, 2.0, std::numbers::pi, 4.5, 6.0}) {
    const auto s = sk::cylinder_surface<double>(1.0, 1.0, {}, angle);
    const auto p = s(1.0, 0.5);
    EXPECT_NEAR(p[0], std::cos(angle), 1e-15);
    EXPECT_NEAR(p[1], std::sin(angle), 1e-15);
    // The arc's angular position is monotone in u and the points stay on the cylinder.
    double last = -1;
    for (int i = 0; i <= 50; ++i) {
      const auto q = s(i / 50.0, 0.25);
      EXPECT_NEAR(std::hypot(q[0], q[1]), 1.0, 2e-16 * 4);
      double t = std::atan2(q[1], q[0]);
      if (t < -1e-12) t += 2 * std::numbers::pi;
      if (i == 50 && angle > 6) t = t < 1 ? t + 2 * std::numbers::pi : t;
      EXPECT_GE(t, last - 1e-12);
      last = t;
    }
  }
}

TEST(SurfacePrimitives, RevolvedSegmentIsTheCylinderAndTheCone) {
  const v3 c{1e6, 5, -3}, ax{0, 1, 0};
  // The segment parallel to the axis at distance 2, in the plane through the reference x.
  const sk::bspline<double> seg(1, {0, 0, 1, 1}, {c[0] + 2, c[1], c[2], c[0] + 2, c[1] + 5, c[2]},
                                3);
  const auto rev = sk::revolve<double>(seg, c, ax);
  const auto cyl = sk::cylinder_surface<double>(2.0, 5.0, {c, ax, {1, 0, 0}});
  const sk::bspline<double> slant(1, {0, 0, 1, 1}, {c[0] + 2, c[1], c[2], c[0], c[1] + 5, c[2]}, 3);
  const auto rev2 = sk::revolve<double>(slant, c, ax);
  const auto cone = sk::cone_surface<double>(2.0, 5.0, {c, ax, {1, 0, 0}});
  // 1e-15 of |c| = 1e6: the coordinates' own rounding.
  on_grid(rev, 20, [&](double u, double v, const std::vector<double>& p) {
    const auto q = cyl(u, v);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], q[k], 1e-9);
  });
  on_grid(rev2, 20, [&](double u, double v, const std::vector<double>& p) {
    const auto q = cone(u, v);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], q[k], 1e-9);
  });
}

TEST(SurfacePrimitives, RevolvedCurvesKeepTheProfileAtEveryAngle) {
  // A random cubic profile in the x-z half plane x > 0 (any form: bezier and ppoly too):
  // every point of the surface at angle theta is the profile point rotated by theta.
  std::mt19937 g(16);
  std::uniform_real_distribution<double> X(0.1, 3), Z(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> cp;
    for (int i = 0; i < 4; ++i) cp.insert(cp.end(), {X(g), 0.0, Z(g)});
    const sk::bezier<double> b(cp, 3);
    const double angle = 0.5 + 5.5 * (trial / 19.0);
    for (const auto& s : {sk::revolve<double>(b, {0, 0, 0}, {0, 0, 1}, angle),
                          sk::revolve<double>(sk::to_ppoly(b), {0, 0, 0}, {0, 0, 1}, angle)}) {
      for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
          const auto p = s(i / 10.0, j / 10.0);
          const auto q = b(j / 10.0);
          EXPECT_NEAR(std::hypot(p[0], p[1]), q[0], 1e-14);
          EXPECT_NEAR(p[2], q[2], 1e-14);
        }
    }
  }
}

TEST(SurfacePrimitives, ExtrusionAndRuledSurfacesHaveTheCurvesAsIsoLines) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> P(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    // A cubic B-spline with 6 points and a quadratic NURBS with 4, far from the origin.
    std::vector<double> a, b, w;
    for (int i = 0; i < 6; ++i) a.insert(a.end(), {1e6 + P(g), P(g), P(g)});
    for (int i = 0; i < 4; ++i) {
      b.insert(b.end(), {1e6 + P(g), P(g), 3 + P(g)});
      w.push_back(0.5 + (P(g) + 1));
    }
    const sk::bspline<double> ca(sk::knot_vector<double>::clamped(6, 3, 2.0, 5.0), a, 3);
    const sk::nurbs<double> cb(sk::knot_vector<double>::clamped(4, 2), b, w, 3);
    const v3 d{P(g), P(g), 1 + P(g)};
    const auto ext = sk::extrude<double>(ca, d);
    const auto rul = sk::ruled_surface<double>(ca, cb);
    EXPECT_EQ(rul.degree_u(), 3);
    for (int i = 0; i <= 20; ++i) {
      const double t = i / 20.0;
      const auto pa = ca(2.0 + 3.0 * t), pb = cb(t);
      for (double v : {0.0, 0.4, 1.0}) {
        const auto e = ext(2.0 + 3.0 * t, v);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], pa[k] + v * d[k], 1e-9);  // 1e-15 * 1e6
      }
      const auto r0 = rul(t, 0.0), r1 = rul(t, 1.0);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(r0[k], pa[k], 1e-9);
        EXPECT_NEAR(r1[k], pb[k], 1e-9);
      }
    }
  }
  // Polynomial curves: the ruled surface is linear in v at fixed u.
  const sk::bspline<double> l0(1, {0, 0, 1, 1}, {0, 0, 0, 1, 0, 0}, 3);
  const sk::bspline<double> l1(2, {0, 0, 0, 1, 1, 1}, {0, 1, 1, 0.5, 1, 2, 1, 1, 1}, 3);
  const auto r = sk::ruled_surface<double>(l0, l1);
  for (double u : {0.0, 0.3, 0.8})
    for (double v : {0.25, 0.5}) {
      const auto p = r(u, v), a = l0(u), b = l1(u);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], (1 - v) * a[k] + v * b[k], 1e-15);
    }
}

TEST(SurfacePrimitives, LoftReproducesEverySectionAtItsParameter) {
  std::mt19937 g(11);
  std::uniform_real_distribution<double> P(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    // Sections of different degrees and knots (elevated and refined to compatibility), far
    // from the origin, stacked along z.
    std::vector<sk::nurbs<double>> sec;
    const int K = 3 + trial % 4;
    for (int k = 0; k < K; ++k) {
      const int p = 1 + (k + trial) % 3;
      const std::size_t n = static_cast<std::size_t>(p) + 1 + static_cast<std::size_t>(k % 3);
      std::vector<double> cp, w;
      for (std::size_t i = 0; i < n; ++i) {
        cp.insert(cp.end(), {1e6 + double(i) + 0.3 * P(g), 0.3 * P(g), 2.0 * k + 0.3 * P(g)});
        w.push_back(1.0);
      }
      sec.emplace_back(sk::knot_vector<double>::clamped(n, p), cp, w, 3);
    }
    std::vector<double> vk;
    const int q = std::min(3, K - 1);
    const auto s = sk::loft(sec, q, sk::parameterization::chord_length, &vk);
    ASSERT_EQ(vk.size(), static_cast<std::size_t>(K));
    EXPECT_EQ(s.degree_v(), q);
    for (int k = 0; k < K; ++k)
      for (int i = 0; i <= 30; ++i) {
        const auto p = s(i / 30.0, vk[k]), c = sec[k](i / 30.0);
        // 1e-14 relative to the coordinates' size (1e6): the interpolation's solve.
        for (int c3 = 0; c3 < 3; ++c3) EXPECT_NEAR(p[c3], c[c3], 1e-14 * 1e6) << k << " " << i;
      }
  }
}

TEST(SurfacePrimitives, LoftOfCirclesIsExactOnEachCircle) {
  // Rational sections of equal weights: three circles of radius 1, 2, 1 at z = 0, 1, 2.
  std::vector<sk::nurbs<double>> sec;
  for (int k = 0; k < 3; ++k) {
    const double r = k == 1 ? 2.0 : 1.0;
    const auto c = sk::nurbs<double>::circle({0, 0}, r);
    std::vector<double> cp;
    for (std::size_t i = 0; i < c.size(); ++i)
      cp.insert(cp.end(), {c.control_points()[2 * i], c.control_points()[2 * i + 1], double(k)});
    sec.emplace_back(c.knots(), cp, std::vector<double>(c.weights().begin(), c.weights().end()), 3);
  }
  std::vector<double> vk;
  const auto s = sk::loft(sec, 2, sk::parameterization::uniform, &vk);
  EXPECT_DOUBLE_EQ(vk[1], 0.5);
  for (int i = 0; i <= 40; ++i) {
    const auto p = s(i / 40.0, 0.5);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 2.0, 1e-14);
    EXPECT_NEAR(p[2], 1.0, 1e-14);
  }
}

TEST(SurfacePrimitives, PlaneIsTheBilinearMap) {
  const auto s = sk::plane_surface<double>({1, 2, 3}, {2, 0, 0}, {0, 0, 5});
  const auto p = s(0.25, 0.5);
  EXPECT_DOUBLE_EQ(p[0], 1.5);
  EXPECT_DOUBLE_EQ(p[1], 2.0);
  EXPECT_DOUBLE_EQ(p[2], 5.5);
}

TEST(SurfacePrimitives, DegenerateInputNamesTheValue) {
  using E = sk::invalid_input;
  EXPECT_THAT([] { (void)sk::sphere_surface<double>(0.0); },
              ThrowsMessage<E>(HasSubstr("radius = 0")));
  EXPECT_THAT([] { (void)sk::sphere_surface<double>(-2.0); },
              ThrowsMessage<E>(HasSubstr("radius = -2")));
  EXPECT_THAT([] { (void)sk::cylinder_surface<double>(1.0, 0.0); },
              ThrowsMessage<E>(HasSubstr("height = 0")));
  EXPECT_THAT(
      [] {
        (void)sk::cylinder_surface<double>(1.0, 1.0, {{0, 0, 0}, {0, 0, 0}});
      },
      ThrowsMessage<E>(HasSubstr("axis = (0, 0, 0) is zero")));
  EXPECT_THAT([] { (void)sk::torus_surface<double>(1.0, 2.0); },
              ThrowsMessage<E>(HasSubstr("minor_radius = 2")));
  EXPECT_THAT([] { (void)sk::cone_surface<double>(1.0, 1.0, {}, 7.0); },
              ThrowsMessage<E>(HasSubstr("angle = 7")));
  EXPECT_THAT(
      [] {
        (void)sk::plane_surface<double>({0, 0, 0}, {1, 0, 0}, {2, 0, 0});
      },
      ThrowsMessage<E>(HasSubstr("parallel")));
  const sk::bspline<double> crossing(1, {0, 0, 1, 1}, {1, 0, 0, -1, 0, 1}, 3);
  EXPECT_THAT(
      [&] {
        (void)sk::revolve<double>(crossing, {0, 0, 0}, {0, 0, 1});
      },
      ThrowsMessage<E>(HasSubstr("control_points[1] = (-1, 0, 1) lies across the axis")));
  const sk::bspline<double> on_axis(1, {0, 0, 1, 1}, {0, 0, 0, 0, 0, 1}, 3);
  EXPECT_THAT(
      [&] {
        (void)sk::revolve<double>(on_axis, {0, 0, 0}, {0, 0, 1});
      },
      ThrowsMessage<E>(HasSubstr("lies on the axis")));
  EXPECT_THAT(
      [&] {
        (void)sk::extrude<double>(on_axis, {0, 0, 0});
      },
      ThrowsMessage<E>(HasSubstr("direction = (0, 0, 0) is zero")));
  const std::vector<sk::bspline<double>> one{on_axis};
  EXPECT_THAT([&] { (void)sk::loft<double>(one); }, ThrowsMessage<E>(HasSubstr("at least 2")));
  const std::vector<sk::bspline<double>> same{on_axis, on_axis};
  EXPECT_THAT([&] { (void)sk::loft<double>(same, 1); },
              ThrowsMessage<E>(HasSubstr("sections[1] coincides with sections[0]")));
}

}  // namespace
