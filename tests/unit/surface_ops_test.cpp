// SPDX-License-Identifier: MIT
// The surface forms' geometry and operations (surface.hpp): normals, fundamental forms and
// curvatures against closed forms (an exact NURBS sphere and cylinder built here from their
// known nets, a plane, the paraboloid z = x^2 + y^2 as a bicubic Bézier patch), and knot
// insertion, refinement, degree elevation, splitting, iso curves and Bézier patches leaving
// every point unchanged: bit for bit with splinekit::rational, to 1e-14 of the net's size
// with doubles on random surfaces, far from the origin and badly scaled.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <splinekit/splinekit.hpp>
#include <vector>

#include "surface_test_knots.hpp"

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using splinekit_test::random_knots;

// A random B-spline surface: degrees 1..4, 5..9 points per direction, points around
// `offset` with spread `scale`, domain [a, a + len] in both directions.
sk::bspline_surface<double> random_surface(std::mt19937& g, double offset, double scale,
                                           double a = 0, double len = 1) {
  const int p = 1 + static_cast<int>(g() % 4), q = 1 + static_cast<int>(g() % 4);
  const std::size_t nu = static_cast<std::size_t>(p) + 1 + g() % 5;
  const std::size_t nv = static_cast<std::size_t>(q) + 1 + g() % 5;
  std::uniform_real_distribution<double> X(-1, 1);
  std::vector<double> cp(nu * nv * 3);
  for (auto& x : cp) x = offset + scale * X(g);
  return sk::bspline_surface<double>(sk::knot_vector<double>(random_knots(g, nu, p, a, a + len), p),
                                     sk::knot_vector<double>(random_knots(g, nv, q, a, a + len), q),
                                     cp, 3);
}

// The exact NURBS sphere of radius r about c: the full circle (9 points, degree 2) along u
// times the half circle from the south to the north pole (5 points) along v.
sk::nurbs_surface<double> sphere(double r, std::array<double, 3> c) {
  const double w = std::sqrt(0.5);
  const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  const double cw[9] = {1, w, 1, w, 1, w, 1, w, 1};
  const double pr[5] = {0, 1, 1, 1, 0}, pz[5] = {-1, -1, 0, 1, 1}, pw[5] = {1, w, 1, w, 1};
  std::vector<double> cp, ws;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 5; ++j) {
      cp.insert(cp.end(), {c[0] + r * cx[i] * pr[j], c[1] + r * cy[i] * pr[j], c[2] + r * pz[j]});
      ws.push_back(cw[i] * pw[j]);
    }
  return sk::nurbs_surface<double>(
      sk::knot_vector<double>({0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1}, 2),
      sk::knot_vector<double>({0, 0, 0, .5, .5, 1, 1, 1}, 2), cp, ws, 3);
}

double dist(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t c = 0; c < a.size(); ++c) m = std::max(m, std::abs(a[c] - b[c]));
  return m;
}

// Sphere: every normal is the outward radius direction, k1 = k2 = H = -1/r (the outward
// normal points away from where the sphere bends), K = 1/r^2, at radii 1e-8..1e8 and centres
// 1e6 radii from the origin (tolerances below).
TEST(SurfaceGeometry, SphereHasConstantCurvature) {
  std::mt19937 g(16);
  std::uniform_real_distribution<double> U(0.01, 0.99);
  for (const double r : {1.0, 3.0, 1e-8, 1e8})
    for (const std::array<double, 3> c :
         {std::array<double, 3>{0, 0, 0}, {1e6 * r, -2e5 * r, 3e4 * r}}) {
      const auto s = sphere(r, c);
      // far out the derivatives carry the rounding of coordinates 1e6 times the radius:
      // ~1e6 eps relative, times the few terms of the quotient rule
      const double rel = c[0] == 0 ? 1e-12 : 1e-7;
      for (int k = 0; k < 200; ++k) {
        const double u = U(g), v = U(g);
        const auto p = s(u, v);
        const auto n = s.normal(u, v);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(n[i], (p[i] - c[i]) / r, rel);
        const auto q = s.curvature(u, v);
        EXPECT_NEAR(q.gaussian * r * r, 1, rel);
        EXPECT_NEAR(q.mean * r, -1, rel);
        EXPECT_NEAR(q.k1 * r, -1, rel);
        EXPECT_NEAR(q.k2 * r, -1, rel);
        EXPECT_NEAR(std::hypot(q.d1[0], q.d1[1], q.d1[2]), 1, 1e-14);
        EXPECT_NEAR(q.d1[0] * n[0] + q.d1[1] * n[1] + q.d1[2] * n[2], 0, 1e-12);
        const auto f = s.fundamental_forms(u, v);
        EXPECT_NEAR(f.L / f.E * r, -1, rel);  // the normal curvature along Su
      }
      // the poles: Su vanishes; the limit normal points out of the sphere
      for (const double u : {0.0, 0.3, 0.5, 1.0}) {
        const auto s0 = s.normal(u, 0.0), s1 = s.normal(u, 1.0);
        EXPECT_NEAR(s0[2], -1, 1e-12);
        EXPECT_NEAR(s1[2], 1, 1e-12);
        EXPECT_NEAR(std::hypot(s0[0], s0[1]), 0, 1e-6);
        EXPECT_THAT([&] { (void)s.curvature(u, 1.0); },
                    ThrowsMessage<sk::numerical_error>(HasSubstr(", 1): Su x Sv = 0")));
      }
    }
}

// Cylinder of radius r about the z axis (full circle along u, a line of height h along v):
// K = 0, k2 = -1/r around the circle, k1 = 0 along the axis (d1 = +-z), H = -1/(2r).
TEST(SurfaceGeometry, CylinderCurvatures) {
  const double w = std::sqrt(0.5);
  const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  const double cw[9] = {1, w, 1, w, 1, w, 1, w, 1};
  for (const double r : {2.0, 1e-8, 1e8}) {
    std::vector<double> cp, ws;
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 2; ++j) {
        cp.insert(cp.end(), {r * cx[i], r * cy[i], 3 * r * j});
        ws.push_back(cw[i]);
      }
    const sk::nurbs_surface<double> s(
        sk::knot_vector<double>({0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1}, 2),
        sk::knot_vector<double>::clamped(2, 1), cp, ws, 3);
    for (int k = 0; k <= 40; ++k) {
      const double u = k / 40.0, v = (k % 7) / 6.0;
      const auto q = s.curvature(u, v);
      EXPECT_NEAR(q.gaussian * r * r, 0, 1e-13);
      EXPECT_NEAR(q.mean * r, -0.5, 1e-13);
      EXPECT_NEAR(q.k1 * r, 0, 1e-13);
      EXPECT_NEAR(q.k2 * r, -1, 1e-13);
      EXPECT_NEAR(std::abs(q.d1[2]), 1, 1e-13);
      const auto p = s(u, v);
      EXPECT_NEAR(q.normal[0], p[0] / r, 1e-14);
      EXPECT_NEAR(q.normal[1], p[1] / r, 1e-14);
    }
  }
}

// A random planar bicubic net (points on a plane through a far point): K = H = 0 and the
// normal is the plane's, at every random (u, v).
TEST(SurfaceGeometry, PlaneIsFlat) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> X(-1, 1);
  const double nx = 1, ny = -2, nz = 2;  // plane normal (1, -2, 2) / 3
  std::vector<double> cp;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) {
      const double a = i + 0.3 * X(g), b = j + 0.3 * X(g);
      // x = 1e6 + a, y = b, z from the plane through (1e6, 0, 5)
      cp.insert(cp.end(), {1e6 + a, b, 5 - (nx * a + ny * b) / nz});
    }
  const sk::bspline_surface<double> s(sk::knot_vector<double>({0, 0, 0, 0, .4, .7, 1, 1, 1, 1}, 3),
                                      sk::knot_vector<double>({0, 0, 0, 0, .5, 1, 1, 1, 1}, 3), cp,
                                      3);
  std::uniform_real_distribution<double> U(0, 1);
  for (int k = 0; k < 300; ++k) {
    const double u = U(g), v = U(g);
    const auto q = s.curvature(u, v);
    // x ~ 1e6 rounds Suu by ~1e6 eps p (p - 1) / span^2 ~ 1e-7 against E ~ 1e2: ~1e-9
    EXPECT_NEAR(q.gaussian, 0, 1e-8);
    EXPECT_NEAR(q.mean, 0, 1e-8);
    EXPECT_NEAR(std::abs(q.normal[0] * nx + q.normal[1] * ny + q.normal[2] * nz) / 3, 1, 1e-12);
  }
}

// z = x^2 + y^2 on [-1, 1]^2 as a bicubic Bézier patch (x^2 has the degree-3 Bernstein
// coefficients 1, -1/3, -1/3, 1), then with knots inserted: K = 4 / (1 + 4x^2 + 4y^2)^2,
// H = 2 (1 + 2x^2 + 2y^2) / (1 + 4x^2 + 4y^2)^(3/2) with the upward normal; at the origin
// K = 4, H = 2, k1 = k2 = 2 exactly (1e-13: a few roundings of the 4x4 contraction).
TEST(SurfaceGeometry, ParaboloidCurvature) {
  const double a[4] = {-1, -1.0 / 3, 1.0 / 3, 1}, b[4] = {1, -1.0 / 3, -1.0 / 3, 1};
  std::vector<double> cp;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) cp.insert(cp.end(), {a[i], a[j], b[i] + b[j]});
  const auto K = sk::knot_vector<double>({-1, -1, -1, -1, 1, 1, 1, 1}, 3);
  const sk::bspline_surface<double> bez(K, K, cp, 3);
  const auto refined = bez.refine_u({-0.5, 0.0, 0.25}).insert_knot_v(0.0, 2);
  for (const auto* s : {&bez, &refined}) {
    const auto q = s->curvature(0.0, 0.0);
    EXPECT_NEAR(q.gaussian, 4, 1e-13);
    EXPECT_NEAR(q.mean, 2, 1e-13);
    EXPECT_NEAR(q.k1, 2, 1e-6);  // k1 - k2 = 2 sqrt(H^2 - K): rounding 1e-13 becomes ~1e-7
    EXPECT_NEAR(q.k2, 2, 1e-6);
    EXPECT_NEAR(q.normal[2], 1, 1e-15);
    std::mt19937 g(3);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int k = 0; k < 100; ++k) {
      const double x = U(g), y = U(g);
      const auto c = s->curvature(x, y);
      const double d = 1 + 4 * x * x + 4 * y * y;
      EXPECT_NEAR(c.gaussian, 4 / (d * d), 1e-12);
      EXPECT_NEAR(c.mean, 2 * (1 + 2 * x * x + 2 * y * y) / std::pow(d, 1.5), 1e-12);
      // k1 = 2 / sqrt(d) (around the axis), k2 = 2 / d^(3/2) (along the meridian)
      EXPECT_NEAR(c.k1, 2 / std::sqrt(d), 1e-9);
      EXPECT_NEAR(c.k2, 2 / std::pow(d, 1.5), 1e-9);
      const auto p = (*s)(x, y);
      EXPECT_NEAR(p[2], x * x + y * y, 1e-15);
    }
  }
}

TEST(SurfaceGeometry, BadPointsAndDimensionsAreNamed) {
  const auto U = sk::knot_vector<double>::clamped(2, 1);
  // a net whose row i = 0 collapses to a point and whose two rows are equal: Su = 0 and Sv = 0
  // on the whole edge u = 0... all four points equal: nothing to take a limit from
  const sk::bspline_surface<double> dot(U, U, std::vector<double>(12, 1.0), 3);
  EXPECT_THAT([&] { (void)dot.normal(0.25, 0.5); },
              ThrowsMessage<sk::numerical_error>(HasSubstr("(u, v) = (0.25, 0.5)")));
  const sk::bspline_surface<double> flat2(U, U, std::vector<double>{0, 0, 0, 1, 1, 0, 1, 1}, 2);
  EXPECT_THAT([&] { (void)flat2.normal(0.5, 0.5); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("it has dim = 2")));
  // a collapsed edge: the row u = 0 is one point (a triangle-like patch); the limit normal
  const sk::bspline_surface<double> tri(U, U,
                                        std::vector<double>{0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0}, 3);
  const auto n = tri.normal(0.0, 0.5);
  EXPECT_NEAR(n[2], 1, 1e-15);
}

// --- Operations leave every point unchanged -------------------------------------------------

// Random surfaces (200, degrees 1..4, repeated knots), near the origin, at 1e6 and scaled by
// 1e-8 and 1e8: insertion, refinement and elevation along u and v keep each point to 1e-14
// of the net's size (|offset| + scale), the split halves agree with the whole on their
// rectangles, iso curves agree with the surface, and the Bézier patches cover it.
TEST(SurfaceOps, OperationsKeepThePointsOnRandomSurfaces) {
  std::mt19937 g(2026);
  std::uniform_real_distribution<double> T(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const double offset = trial % 4 == 1 ? 1e6 : 0;
    const double scale = trial % 4 == 2 ? 1e-8 : trial % 4 == 3 ? 1e8 : 1;
    const double a = trial % 5 == 0 ? 1e6 : 0;  // a domain far from the origin
    const auto s = random_surface(g, offset, scale, a, 1);
    const double tol = 1e-14 * (offset + scale) * 8;  // a few roundings of O(p q) terms
    const double ui = a + T(g), vi = a + T(g);
    const std::vector<std::pair<const char*, sk::bspline_surface<double>>> same{
        {"insert_knot_u", s.insert_knot_u(ui, 1 + g() % 2)},
        {"insert_knot_v", s.insert_knot_v(vi)},
        {"refine_u", s.refine_u({a + T(g), a + T(g), a + 0.5})},
        {"refine_v", s.refine_v({a + T(g), a + 0.25})},
        {"elevate_u", s.elevate_u(1)},
        {"elevate_v", s.elevate_v(2)}};
    const auto [l, r] = s.split_u(ui);
    const auto [lo, hi] = s.split_v(vi);
    const auto patches = s.bezier_patches();
    for (int k = 0; k < 20; ++k) {
      const double u = a + T(g), v = a + T(g);
      const auto p = s(u, v);
      for (const auto& [name, t] : same) EXPECT_LE(dist(t(u, v), p), tol) << name << " " << trial;
      EXPECT_LE(dist((u <= ui ? l : r)(u, v), p), tol) << trial;
      EXPECT_LE(dist((v <= vi ? lo : hi)(u, v), p), tol) << trial;
      EXPECT_LE(dist(s.iso_u(u)(v), p), tol) << trial;
      EXPECT_LE(dist(s.iso_v(v)(u), p), tol) << trial;
      std::size_t hits = 0;
      for (const auto& b : patches) {
        const auto du = b.domain_u(), dv = b.domain_v();
        if (du.lo <= u && u <= du.hi && dv.lo <= v && v <= dv.hi) {
          ++hits;
          EXPECT_LE(dist(b(u, v), p), tol) << trial;
        }
      }
      EXPECT_GE(hits, 1u);
    }
    EXPECT_EQ(same[4].second.degree_u(), s.degree_u() + 1);
    EXPECT_EQ(same[5].second.degree_v(), s.degree_v() + 2);
    EXPECT_EQ(same[1].second.size_v(), s.size_v() + 1);
    for (const auto& b : patches) {
      EXPECT_EQ(b.size_u(), static_cast<std::size_t>(s.degree_u()) + 1);
      EXPECT_EQ(b.size_v(), static_cast<std::size_t>(s.degree_v()) + 1);
    }
  }
}

// Exact rationals: every operation reproduces the points bit for bit (operator==).
TEST(SurfaceOps, ExactRationalOperationsAreExact) {
  using Q = sk::rational;
  const std::vector<Q> U{0, 0, 0, Q(1, 3), Q(1, 2), 1, 1, 1};
  const std::vector<Q> V{0, 0, 0, 0, Q(2, 3), 1, 1, 1, 1};
  const std::size_t nu = 5, nv = 5;
  std::vector<Q> cp, w;
  for (std::size_t k = 0; k < nu * nv * 3; ++k)
    cp.push_back(Q(static_cast<long long>(k * k % 19) - 9, 7));
  for (std::size_t k = 0; k < nu * nv; ++k) w.push_back(Q(static_cast<long long>(1 + k % 4), 3));
  const sk::bspline_surface<Q> s(sk::knot_vector<Q>(U, 2), sk::knot_vector<Q>(V, 3), cp, 3);
  const sk::nurbs_surface<Q> n(sk::knot_vector<Q>(U, 2), sk::knot_vector<Q>(V, 3), cp, w, 3);
  const auto e = s.elevate_u().elevate_v(2).insert_knot_u(Q(1, 5)).refine_v({Q(1, 7), Q(2, 3)});
  const auto en = n.elevate_u().elevate_v().insert_knot_v(Q(1, 5), 2).refine_u({Q(1, 7)});
  const auto [l, r] = n.split_u(Q(2, 5));
  const auto [lo, hi] = s.split_v(Q(3, 4));
  const auto patches = n.bezier_patches();
  EXPECT_EQ(patches.size(), 3u * 2u);
  for (const Q& u : {Q(0), Q(1, 5), Q(1, 3), Q(2, 5), Q(3, 4), Q(1)})
    for (const Q& v : {Q(0), Q(1, 4), Q(2, 3), Q(1)}) {
      const auto p = s(u, v), pn = n(u, v);
      EXPECT_EQ(e(u, v), p);
      EXPECT_EQ(en(u, v), pn);
      EXPECT_EQ((u <= Q(2, 5) ? l : r)(u, v), pn);
      EXPECT_EQ((v <= Q(3, 4) ? lo : hi)(u, v), p);
      EXPECT_EQ(s.iso_u(u)(v), p);
      EXPECT_EQ(s.iso_v(v)(u), p);
      EXPECT_EQ(n.iso_u(u)(v), pn);
      EXPECT_EQ(n.iso_v(v)(u), pn);
      for (const auto& b : patches)
        if (b.domain_u().lo <= u && u <= b.domain_u().hi && b.domain_v().lo <= v &&
            v <= b.domain_v().hi) {
          EXPECT_EQ(b(u, v), pn);
        }
      // the derivatives too (insertion keeps the parameterization)
      EXPECT_EQ(e.derivative(u, v, 1, 1), s.derivative(u, v, 1, 1));
    }
}

// The NURBS sphere refined and elevated is still the sphere (radius 1 to 1e-15), and its iso
// curves are circles on it.
TEST(SurfaceOps, NurbsSphereOperations) {
  const auto s = sphere(1, {0, 0, 0});
  const auto t = s.elevate_u().refine_v({0.1, 0.3, 0.3}).insert_knot_u(0.6, 2);
  const auto [l, r] = s.split_v(0.4);
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double u = i / 20.0, v = j / 20.0;
      for (const auto& p : {t(u, v), (v <= 0.4 ? l : r)(u, v), s.iso_u(u)(v), s.iso_v(v)(u)})
        EXPECT_NEAR(std::hypot(p[0], p[1], p[2]), 1, 2e-15);
      EXPECT_LE(dist(t(u, v), s(u, v)), 1e-15);
    }
  EXPECT_EQ(s.bezier_patches().size(), 4u * 2u);
}

TEST(SurfaceOps, BadParametersAreNamed) {
  const auto s = sphere(1, {0, 0, 0});
  EXPECT_THAT([&] { (void)s.split_v(1.0); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("along v: split parameter")));
  EXPECT_THAT([&] { (void)s.split_u(-0.5); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("u = -0.5 must lie strictly inside")));
  EXPECT_THAT([&] { (void)s.iso_v(2.0); }, ThrowsMessage<sk::out_of_domain>(HasSubstr("along v:")));
  EXPECT_THAT([&] { (void)s.insert_knot_u(0.25, 2); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("0.25")));
  EXPECT_EQ(s.iso_v(2.0, sk::boundary::clamp)(0.3), s(0.3, 1.0));
}

}  // namespace
