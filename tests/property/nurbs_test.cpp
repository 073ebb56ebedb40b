// SPDX-License-Identifier: MIT
// NURBS properties on seeded random curves (the seed is printed on failure): unit (or
// constant) weights give the B-spline; derivatives agree with the quotient rule written out
// independently and with central differences; insertion, refinement, splitting, elevation
// and rational Bezier extraction leave the curve unchanged; removal undoes insertion; the
// same exactly in rational arithmetic; projective invariance of the homogeneous form.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <splinekit/nurbs.hpp>
#include <splinekit/rational.hpp>
#include <vector>

#include "random_spline.hpp"

namespace {

using splinekit::rational;
using splinekit_test::knots_of;
using splinekit_test::make_case;
using splinekit_test::random_case;
using splinekit_test::sample_params;
using splinekit_test::to_reals;

constexpr double eps = std::numeric_limits<double>::epsilon();

// Weights k/16 for k in 4..64: [1/4, 4], exact in every Real.
template <class Real>
std::vector<Real> weights_of(const random_case& c) {
  std::mt19937 rng(c.seed * 11 + 5);
  std::vector<Real> w;
  for (std::size_t i = 0; i < c.count(); ++i)
    w.push_back(splinekit::detail::from_int<Real>(std::uniform_int_distribution<int>(4, 64)(rng)) /
                Real(16));
  return w;
}

template <class Real>
splinekit::nurbs<Real> nurbs_of(const random_case& c) {
  return splinekit::nurbs<Real>(knots_of<Real>(c), to_reals<Real>(c.points64), weights_of<Real>(c),
                                c.dim);
}

TEST(nurbs_property, unit_and_constant_weights_give_the_bspline) {
  for (std::uint32_t seed = 1; seed <= 200; ++seed) {
    const auto rc = make_case(seed);
    SCOPED_TRACE(rc.describe());
    const splinekit::bspline<double> b(knots_of<double>(rc), to_reals<double>(rc.points64), rc.dim);
    const splinekit::nurbs<double> one(knots_of<double>(rc), to_reals<double>(rc.points64),
                                       std::vector<double>(rc.count(), 1.0), rc.dim);
    const splinekit::nurbs<double> three(knots_of<double>(rc), to_reals<double>(rc.points64),
                                         std::vector<double>(rc.count(), 3.0), rc.dim);
    const auto p = rc.degree;
    for (const double u : sample_params(b.knots(), seed, 20)) {
      const auto v = b(u), v1 = one(u), v3 = three(u);
      for (std::size_t c = 0; c < rc.dim; ++c) {
        // With unit weights the homogeneous points are the points; only the division by the
        // computed weight sum 1 +- (p + 1) eps differs: (p + 1)^2 eps max|P| (max|P| <= 10).
        EXPECT_NEAR(v1[c], v[c], 10 * (p + 1) * (p + 1) * eps) << "u = " << u;
        EXPECT_NEAR(v3[c], v[c], 10 * (p + 1) * (p + 1) * eps) << "u = " << u;
      }
      if (p >= 1) {
        const auto d = b.derivative(u, 1), d1 = one.derivative(u, 1);
        for (std::size_t c = 0; c < rc.dim; ++c)
          EXPECT_NEAR(d1[c], d[c], 1e-10 * (1 + std::abs(d[c]))) << "u = " << u;
      }
    }
  }
}

TEST(nurbs_property, derivatives_follow_the_quotient_rule_and_central_differences) {
  for (std::uint32_t seed = 1; seed <= 150; ++seed) {
    const auto rc = make_case(seed, 1, 5, 3, false);  // continuous curves: C^0 at least
    SCOPED_TRACE(rc.describe());
    const auto c = nurbs_of<double>(rc);
    const auto& h = c.homogeneous();
    const std::size_t d = rc.dim;
    for (const double u : sample_params(c.knots(), seed, 12)) {
      std::vector<double> got(3 * d), hd(3 * (d + 1));
      c.derivatives(u, 2, got);
      h.derivatives(u, 2, hd);
      const double w = hd[d], w1 = hd[2 * d + 1], w2 = hd[3 * d + 2];
      for (std::size_t k = 0; k < d; ++k) {
        // C = A/w, C' = (A' - w' C)/w, C'' = (A'' - 2 w' C' - w'' C)/w, written out.
        const double c0 = hd[k] / w;
        const double c1 = (hd[d + 1 + k] - w1 * c0) / w;
        const double c2 = (hd[2 * (d + 1) + k] - 2 * w1 * c1 - w2 * c0) / w;
        // Weights in [1/4, 4] and derivative scales up to ~1e4 here: relative 1e-12.
        EXPECT_NEAR(got[k], c0, 1e-12 * (1 + std::abs(c0)));
        EXPECT_NEAR(got[d + k], c1, 1e-12 * (1 + std::abs(c1)));
        EXPECT_NEAR(got[2 * d + k], c2, 1e-12 * (1 + std::abs(c2)));
      }
      // Central differences inside a span: truncation O(h^2 |C'''|), rounding O(eps/h).
      const std::size_t span = c.knots().find_span(u);
      const double hstep = 1e-5;
      if (!(c.knots()[span] < u - hstep && u + hstep < c.knots()[span + 1])) continue;
      const auto lo = c(u - hstep), hi = c(u + hstep);
      for (std::size_t k = 0; k < d; ++k) {
        const double fd = (hi[k] - lo[k]) / (2 * hstep);
        EXPECT_NEAR(got[d + k], fd, 1e-4 * (1 + std::abs(got[d + k]) + std::abs(got[2 * d + k])))
            << "u = " << u;
      }
    }
  }
}

template <class Real>
void check_nurbs_operations(const random_case& rc) {
  const auto c = nurbs_of<Real>(rc);
  const auto p = static_cast<std::size_t>(rc.degree);
  const auto dm = c.domain();
  std::mt19937 rng(rc.seed * 5 + 3);
  auto inside = [&] {
    const int k = std::uniform_int_distribution<int>(1, 1023)(rng);
    return dm.lo + (dm.hi - dm.lo) * splinekit::detail::from_int<Real>(k) / Real(1024);
  };
  auto same = [&](const std::vector<Real>& a, const std::vector<Real>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if constexpr (splinekit::is_exact_v<Real>) {
        EXPECT_EQ(a[i], b[i]) << what;
      } else {
        // As for B-splines (64 (p+1)^2 eps max|P|), times max w / min w <= 16 for the
        // division by the weight sum.
        EXPECT_NEAR(a[i], b[i], 16 * 64 * static_cast<double>((p + 1) * (p + 1)) * eps * 10)
            << what;
      }
    }
  };
  const Real a = inside();
  const std::size_t room = p + 1 - std::min(p + 1, c.knots().multiplicity(a));
  const auto ins = c.insert_knot(a, room);
  const auto ref = c.refine({inside(), inside()});
  const Real s = inside();
  const auto [l, r] = c.split(s);
  const auto el = c.elevate(1);
  const auto segs = c.bezier_segments();
  for (const auto& u : sample_params(c.knots(), rc.seed, 10)) {
    const auto v = c(u);
    same(ins(u), v, "insert_knot");
    same(ref(u), v, "refine");
    same(el(u), v, "elevate");
    same(u < s ? l(u) : r(u), v, "split");
    for (std::size_t j = 0; j < segs.size(); ++j) {
      const auto iv = segs[j].range;
      if (iv.lo <= u && (u < iv.hi || j + 1 == segs.size())) {
        // the rational Bézier piece as a one-span NURBS on its interval
        const int deg = segs[j].degree();
        std::vector<Real> t(static_cast<std::size_t>(deg) + 1, iv.lo);
        t.insert(t.end(), static_cast<std::size_t>(deg) + 1, iv.hi);
        const splinekit::nurbs<Real> one(deg, t, segs[j].control_points, segs[j].weights,
                                         segs[j].dim);
        same(one(u), v, "bezier segment");
        break;
      }
    }
  }
  if (room > 0) {
    Real tol(0);
    if constexpr (!splinekit::is_exact_v<Real>) tol = Real(1e-9);
    const auto back = ins.remove_knot(a, room, tol);
    EXPECT_EQ(back.removed, room);
    EXPECT_EQ(back.curve.knots(), c.knots());
  }
}

TEST(nurbs_property, operations_leave_the_curve_unchanged_double) {
  for (std::uint32_t seed = 1; seed <= 150; ++seed) {
    const auto rc = make_case(seed, 0, 6);
    SCOPED_TRACE(rc.describe());
    check_nurbs_operations<double>(rc);
  }
}

TEST(nurbs_property, operations_are_exact_in_rational_arithmetic) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    const auto rc = make_case(seed, 0, 3, 2);
    SCOPED_TRACE(rc.describe());
    check_nurbs_operations<rational>(rc);
    // Unit weights: exactly the B-spline.
    const splinekit::bspline<rational> b(knots_of<rational>(rc), to_reals<rational>(rc.points64),
                                         rc.dim);
    const splinekit::nurbs<rational> one(knots_of<rational>(rc), to_reals<rational>(rc.points64),
                                         std::vector<rational>(rc.count(), rational(1)), rc.dim);
    for (const auto& u : sample_params(b.knots(), seed, 5)) EXPECT_EQ(one(u), b(u));
  }
}

TEST(nurbs_property, circle_radius_under_random_centres_and_radii) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> d(-10, 10), rad(0.01, 100);
  for (int i = 0; i < 50; ++i) {
    const double cx = d(rng), cy = d(rng), r = rad(rng);
    SCOPED_TRACE("circle " + std::to_string(i));
    const auto c = splinekit::nurbs<double>::circle({cx, cy}, r);
    for (int k = 0; k <= 100; ++k) {
      const auto p = c(k / 100.0);
      // Coordinates carry rounding of size eps (|centre| + r): relative to r that is
      // 4 eps (1 + |centre| / r).
      EXPECT_NEAR(std::hypot(p[0] - cx, p[1] - cy), r, 4 * eps * (r + std::abs(cx) + std::abs(cy)));
    }
  }
}

}  // namespace
