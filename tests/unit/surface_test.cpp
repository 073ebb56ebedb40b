// SPDX-License-Identifier: MIT
// bspline_surface and nurbs_surface (surface.hpp): the point and partial derivatives against
// independent references — the surface as a curve of curves (splinekit's bspline, a separate
// code path), the double sum of Cox–de Boor basis values in exact rationals, and the closed
// form of an exact NURBS cylinder — and the messages of bad nets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <vector>

#include "surface_test_knots.hpp"

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using splinekit_test::random_knots;

// The surface as a curve of curves: each row i of the net is a curve in v; its points
// (or derivatives) at v are the control points of a curve in u.
std::vector<double> curve_of_curves(const sk::bspline_surface<double>& s, double u, double v,
                                    int ku, int kv) {
  const std::size_t nu = s.size_u(), nv = s.size_v(), d = s.dim();
  std::vector<double> col;
  for (std::size_t i = 0; i < nu; ++i) {
    std::vector<double> row;
    for (std::size_t j = 0; j < nv; ++j) {
      const auto p = s.control_point(i, j);
      row.insert(row.end(), p.begin(), p.end());
    }
    const sk::bspline<double> c(s.knots_v(), row, d);
    const auto q = c.derivative(v, kv);
    col.insert(col.end(), q.begin(), q.end());
  }
  return sk::bspline<double>(s.knots_u(), col, d).derivative(u, ku);
}

TEST(Surface, BilinearPatchMidpoint) {
  const sk::bspline_surface<double> s(sk::knot_vector<double>::clamped(2, 1),
                                      sk::knot_vector<double>::clamped(2, 1),
                                      {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 1}, 3);
  EXPECT_EQ(s(0.5, 0.5), (std::vector<double>{0.5, 0.5, 0.25}));
  EXPECT_EQ(s(1, 1), (std::vector<double>{1, 1, 1}));  // the corner, the left limit at the end
  EXPECT_EQ(s.derivative(0.5, 0.5, 1, 1), (std::vector<double>{0, 0, 1}));  // z = uv
  EXPECT_EQ(s.derivative(0.5, 0.5, 2, 0), (std::vector<double>{0, 0, 0}));  // above the degree
}

// Random surfaces of degrees 1..5 in 1..3 dimensions, non-uniform knots with repeats, far
// from the origin: every partial derivative up to (3, 3) against the curve of curves.
// Tolerance: both sum the same products in another order, so they differ by rounding of
// the terms: about eps times the control points' size (1e6) times the size of the derivative
// basis functions, which is at most (2 p / h_min)^k for the shortest non-empty span h_min;
// 1e-11 of that bound leaves room for the ~(p + 1)(q + 1) terms of each sum.
TEST(Surface, PartialDerivativesEqualTheCurveOfCurves) {
  std::mt19937 g(20261222);
  std::uniform_real_distribution<double> X(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 5, q = 1 + (trial / 5) % 4;
    const std::size_t nu = static_cast<std::size_t>(p) + 1 + g() % 5;
    const std::size_t nv = static_cast<std::size_t>(q) + 1 + g() % 5;
    const std::size_t d = 1 + trial % 3;
    const double a = trial % 2 ? 1e6 : -3, b = a + (trial % 3 ? 2.0 : 1e-3);
    std::vector<double> cp(nu * nv * d);
    for (auto& x : cp) x = 1e6 + 10 * X(g);
    const sk::bspline_surface<double> s(sk::knot_vector<double>(random_knots(g, nu, p, a, b), p),
                                        sk::knot_vector<double>(random_knots(g, nv, q, -b, -a), q),
                                        cp, d);
    const auto factor = [](const sk::knot_vector<double>& t) {
      double h = std::numeric_limits<double>::infinity();
      const auto x = t.values();
      for (std::size_t i = 0; i + 1 < x.size(); ++i)
        if (x[i + 1] > x[i]) h = std::min(h, x[i + 1] - x[i]);
      return 2 * t.degree() / h;
    };
    const double fu = factor(s.knots_u()), fv = factor(s.knots_v());
    std::uniform_real_distribution<double> Uu(a, b), Uv(-b, -a);
    for (int k = 0; k < 20; ++k) {
      const double u = k == 0 ? a : (k == 1 ? b : Uu(g));
      const double v = k == 0 ? -a : (k == 1 ? -b : Uv(g));
      std::vector<double> all(16 * d);
      s.derivatives(u, v, 3, all);
      for (int ku = 0; ku <= 3; ++ku)
        for (int kv = 0; kv <= 3; ++kv) {
          const auto want = curve_of_curves(s, u, v, ku, kv);
          const auto got = s.derivative(u, v, ku, kv);
          const double scale = 1e6 * std::pow(fu, ku) * std::pow(fv, kv);
          for (std::size_t c = 0; c < d; ++c) {
            EXPECT_NEAR(got[c], want[c], 1e-11 * scale) << trial << " " << ku << kv;
            const double in_all = ku + kv <= 3 ? got[c] : 0.0;
            EXPECT_EQ(
                all[(static_cast<std::size_t>(ku) * 4 + static_cast<std::size_t>(kv)) * d + c],
                in_all);
          }
        }
      EXPECT_EQ(std::vector<double>(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(d)),
                s(u, v));
    }
  }
}

// Exact arithmetic: the point is the double sum of basis values (Cox–de Boor, basis()).
TEST(Surface, ExactRationalPointIsTheDoubleSumOfBasisValues) {
  using Q = sk::rational;
  const std::vector<Q> U{0, 0, 0, Q(1, 3), Q(1, 2), 1, 1, 1};
  const std::vector<Q> V{0, 0, Q(1, 4), Q(2, 3), 1, 1};
  const std::size_t nu = 5, nv = 4;
  std::vector<Q> cp;
  for (std::size_t k = 0; k < nu * nv * 2; ++k)
    cp.push_back(Q(static_cast<long long>(k * k % 17), 7));
  const sk::bspline_surface<Q> s(sk::knot_vector<Q>(U, 2), sk::knot_vector<Q>(V, 1), cp, 2);
  for (const Q& u : {Q(0), Q(1, 5), Q(1, 3), Q(3, 4), Q(1)})
    for (const Q& v : {Q(0), Q(1, 4), Q(1, 2), Q(1)}) {
      std::vector<Q> want(2, Q(0));
      for (std::size_t i = 0; i < nu; ++i)
        for (std::size_t j = 0; j < nv; ++j) {
          const Q w =
              sk::basis(std::span<const Q>(U), 2, i, u) * sk::basis(std::span<const Q>(V), 1, j, v);
          for (std::size_t c = 0; c < 2; ++c) want[c] += w * cp[(i * nv + j) * 2 + c];
        }
      EXPECT_EQ(s(u, v), want);
    }
}

// An exact quarter cylinder of radius 2 about the z axis: the rational quadratic arc along u,
// a line along v. Every point at radius 2 (1e-15 relative: a few roundings of the quotient),
// S_v the axis direction, S_u perpendicular to the radius; with equal weights the NURBS
// surface is the B-spline surface.
TEST(Surface, NurbsQuarterCylinderIsExact) {
  const double r = 2, h = 3, w = std::sqrt(0.5);
  const std::vector<double> cp{r, 0, 0, r, 0, h, r, r, 0, r, r, h, 0, r, 0, 0, r, h};
  const sk::nurbs_surface<double> s(sk::knot_vector<double>::clamped(3, 2),
                                    sk::knot_vector<double>::clamped(2, 1), cp, {1, 1, w, w, 1, 1},
                                    3);
  for (int i = 0; i <= 50; ++i)
    for (int j = 0; j <= 4; ++j) {
      const double u = i / 50.0, v = j / 4.0;
      const auto p = s(u, v);
      EXPECT_NEAR(std::hypot(p[0], p[1]), r, 1e-15 * r);
      EXPECT_NEAR(p[2], v * h, 1e-15 * h);
      const auto su = s.derivative(u, v, 1, 0), sv = s.derivative(u, v, 0, 1);
      EXPECT_NEAR(su[0] * p[0] + su[1] * p[1], 0, 1e-13);
      EXPECT_NEAR(sv[2], h, 1e-14);
      EXPECT_NEAR(std::hypot(sv[0], sv[1]), 0, 1e-14);
      // the mixed and second derivatives by the quotient rule against a central difference of
      // the first ones (step 1e-5: truncation ~1e-10 at these curvatures)
      const double e = 1e-5;
      if (i > 0 && i < 50) {
        const auto a = s.derivative(u + e, v, 1, 0), b = s.derivative(u - e, v, 1, 0);
        const auto suu = s.derivative(u, v, 2, 0);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(suu[c], (a[c] - b[c]) / (2 * e), 1e-7);
      }
      EXPECT_NEAR(s.derivative(u, v, 1, 1)[2], 0, 1e-13);
    }
  const sk::nurbs_surface<double> flat(sk::knot_vector<double>::clamped(3, 2),
                                       sk::knot_vector<double>::clamped(2, 1), cp,
                                       std::vector<double>(6, 2.5), 3);
  const sk::bspline_surface<double> plain(sk::knot_vector<double>::clamped(3, 2),
                                          sk::knot_vector<double>::clamped(2, 1), cp, 3);
  for (double u : {0.0, 0.3, 0.77, 1.0})
    for (int ku = 0; ku <= 2; ++ku) {
      const auto a = flat.derivative(u, 0.4, ku, 1), b = plain.derivative(u, 0.4, ku, 1);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-13);
    }
}

TEST(Surface, BadNetsNameTheValue) {
  const auto U = sk::knot_vector<double>::clamped(3, 2);
  const auto V = sk::knot_vector<double>::clamped(2, 1);
  EXPECT_THAT(
      [&] { sk::bspline_surface<double>(U, V, std::vector<double>(17), 3); },
      ThrowsMessage<sk::invalid_input>(HasSubstr("need 3 x 2 points of dim 3 = 18 values")));
  std::vector<double> cp(18, 1.0);
  cp[10] = std::nan("");
  EXPECT_THAT([&] { sk::bspline_surface<double>(U, V, cp, 3); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("control_points[1][1][1] = nan")));
  EXPECT_THAT(
      [&] {
        sk::nurbs_surface<double>(U, V, std::vector<double>(18), {1, 1, 1, 0, 1, 1}, 3);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("weights[1][1] = 0 must be finite and positive")));
  EXPECT_THAT(
      [&] {
        sk::nurbs_surface<double>(U, V, std::vector<double>(18), {1, 1}, 3);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("weights has 2 values for 3 x 2 = 6")));
  const sk::bspline_surface<double> s(U, V, std::vector<double>(18), 3);
  EXPECT_THAT([&] { (void)s(0.5, 1.5); },
              ThrowsMessage<sk::out_of_domain>(HasSubstr("v = 1.5 is outside the domain [0, 1]")));
  EXPECT_EQ(s(0.5, 1.5, sk::boundary::clamp), s(0.5, 1.0));
}

}  // namespace
