// SPDX-License-Identifier: MIT
// Issue 5 asks for geometry on every form (B-spline, NURBS, piecewise polynomial, Bézier).
// One curve written in each form must give the same arc length, u(s), frames, closest
// points, flattening, bounds and intersections: the forms only differ in their evaluator
// (de Boor, homogeneous de Boor, Horner on the power form, de Casteljau), so the answers
// agree to rounding. Two curves: a 3-span cubic (bspline, nurbs with unit weights,
// ppoly) and a single cubic (those and the bezier), in 2-D and 3-D.

#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <splinekit/arc_length.hpp>
#include <splinekit/bounds.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/flatten.hpp>
#include <splinekit/frames.hpp>
#include <splinekit/intersect.hpp>
#include <splinekit/project.hpp>
#include <splinekit/reparam.hpp>
#include <string>
#include <vector>

namespace sk = splinekit;

namespace {

// Everything the geometry headers compute for one curve, flattened to numbers.
struct answers {
  double length = 0;
  std::vector<double> u_of_s, equal, frame, closest, box, flat_max, hits, self_hits, rmf;
  std::size_t flat_count = 0;
};

// Largest distance from dense curve samples to the polyline (each sample against the segment
// whose parameter interval holds it).
template <class C>
double flatten_deviation(const C& c, const sk::polyline<double>& poly) {
  double worst = 0;
  for (std::size_t i = 0; i + 1 < poly.size(); ++i)
    for (int k = 0; k <= 16; ++k) {
      const double u =
          poly.parameters[i] + (poly.parameters[i + 1] - poly.parameters[i]) * k / 16.0;
      const auto p = c(std::min(u, poly.parameters[i + 1]));
      worst = std::max(
          worst, sk::detail::distance_to_segment<double>(p, poly.point(i), poly.point(i + 1)));
    }
  return worst;
}

template <class C>
answers compute(const C& c) {
  answers a;
  const auto dom = c.domain();
  const std::size_t dim = c.dim();
  a.length = sk::arc_length(c, 1e-13).length;
  const sk::arc_length_table<C> table(c, 1e-13);
  for (double f : {0.1, 0.35, 0.5, 0.8}) a.u_of_s.push_back(table.parameter_at(f * a.length));
  a.equal = table.equal_arc_length(9);
  for (double f : {0.05, 0.3, 0.55, 0.9}) {
    const auto fr = sk::frenet(c, dom.lo + f * (dom.hi - dom.lo));
    a.frame.insert(a.frame.end(), fr.tangent.begin(), fr.tangent.end());
    a.frame.insert(a.frame.end(), fr.normal.begin(), fr.normal.end());
    a.frame.push_back(fr.curvature);
    a.frame.push_back(fr.torsion);
  }
  std::vector<double> q;
  for (double v : {2.5, -0.5, 1.0, 3.0, 0.2, 4.0}) q.push_back(v);
  q.resize(dim == 2 ? 6 : 9, 0.5);
  for (const auto& r : sk::closest_points(c, std::span<const double>(q))) {
    a.closest.push_back(r.u);
    a.closest.push_back(r.distance);
  }
  const auto b = sk::bounding_box(c);
  a.box.insert(a.box.end(), b.lo.begin(), b.lo.end());
  a.box.insert(a.box.end(), b.hi.begin(), b.hi.end());
  const auto poly = sk::flatten(c, 1e-4);
  a.flat_count = poly.size();
  a.flat_max.push_back(flatten_deviation(c, poly));
  std::vector<double> us;
  for (int i = 0; i <= 20; ++i) us.push_back(dom.lo + (dom.hi - dom.lo) * i / 20.0);
  for (const auto& f : sk::rotation_minimizing_frames(c, std::span<const double>(us))) {
    a.rmf.insert(a.rmf.end(), f.normal.begin(), f.normal.end());
  }
  if (dim == 2) {
    const sk::bezier<double> line({-1, 1.2, 5, 1.5}, 2);
    for (const auto& h : sk::intersections(c, line, 1e-11)) {
      a.hits.push_back(h.u_a);
      a.hits.push_back(h.u_b);
    }
    for (const auto& h : sk::self_intersections(c, 1e-11)) {
      a.self_hits.push_back(h.u_a);
      a.self_hits.push_back(h.u_b);
    }
  }
  return a;
}

void same(const std::vector<double>& x, const std::vector<double>& y, double tol,
          const std::string& what) {
  ASSERT_EQ(x.size(), y.size()) << what;
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_NEAR(x[i], y[i], tol) << what << "[" << i << "]";
}

// Tolerances: coordinates and lengths are O(1..10); evaluators differ by a few hundred ulp at
// most (power form on spans of width ~0.3, rational de Boor with unit weights), and every
// iterative answer (u(s), Newton in closest point and intersections) stops at rounding of
// its own residual. 1e-10 covers that with margin; the closest-point parameter is flatter
// (the distance is quadratic in u near the minimum), so it gets 1e-7 and its distance 1e-12.
void compare(const answers& ref, const answers& got, const std::string& form) {
  EXPECT_NEAR(got.length, ref.length, 1e-11) << form;
  same(ref.u_of_s, got.u_of_s, 1e-10, form + " u(s)");
  same(ref.equal, got.equal, 1e-10, form + " equal arc length");
  same(ref.frame, got.frame, 1e-9, form + " frenet");
  ASSERT_EQ(ref.closest.size(), got.closest.size());
  for (std::size_t i = 0; i < ref.closest.size(); i += 2) {
    EXPECT_NEAR(got.closest[i], ref.closest[i], 1e-7) << form << " closest u " << i / 2;
    EXPECT_NEAR(got.closest[i + 1], ref.closest[i + 1], 1e-12) << form << " distance " << i / 2;
  }
  same(ref.box, got.box, 1e-12, form + " bounding box");
  // Flattening decides by control points, which differ by rounding between forms: counts
  // may differ by a vertex or two, but every form stays within its tolerance.
  EXPECT_NEAR(static_cast<double>(got.flat_count), static_cast<double>(ref.flat_count), 2.0)
      << form;
  EXPECT_LE(got.flat_max[0], 1e-4 * (1 + 1e-9)) << form;
  same(ref.rmf, got.rmf, 1e-9, form + " rotation-minimizing normals");
  same(ref.hits, got.hits, 1e-10, form + " intersections");
  same(ref.self_hits, got.self_hits, 1e-10, form + " self-intersections");
}

sk::nurbs<double> unit_weights(const sk::bspline<double>& b) {
  return sk::nurbs<double>(
      b.knots(), std::vector<double>(b.control_points().begin(), b.control_points().end()),
      std::vector<double>(b.size(), 1.0), b.dim());
}

}  // namespace

TEST(geometry_forms, three_span_cubic_in_bspline_nurbs_and_ppoly_forms) {
  // A clamped cubic that crosses itself (so that self_intersections has crossings to agree
  // on), with non-uniform interior knots.
  for (std::size_t dim : {2u, 3u}) {
    std::vector<double> cp{0, 0, 4, 3, 3, -1, -1, 2, 1, 4, 4, 1};
    if (dim == 3) {
      std::vector<double> p3;
      for (std::size_t i = 0; i < cp.size(); i += 2)
        p3.insert(p3.end(), {cp[i], cp[i + 1], 0.3 * static_cast<double>(i)});
      cp = p3;
    }
    const sk::bspline<double> b(3, {0, 0, 0, 0, 0.3, 0.75, 1, 1, 1, 1}, cp, dim);
    const auto ref = compute(b);
    if (dim == 2) {
      // Three crossings (u_a, u_b) ~ (0.0318, 0.5158), (0.1510, 0.9766), (0.1790, 0.9801), as a
      // 4000-segment polyline of the curve also crosses itself.
      EXPECT_EQ(ref.self_hits.size(), 6u);
      EXPECT_FALSE(ref.hits.empty());
    }
    SCOPED_TRACE("dim " + std::to_string(dim));
    compare(ref, compute(unit_weights(b)), "nurbs");
    compare(ref, compute(sk::to_ppoly(b)), "ppoly");
  }
}

TEST(geometry_forms, single_cubic_in_all_four_forms) {
  for (std::size_t dim : {2u, 3u}) {
    std::vector<double> cp{0, 0, 1, 3, 3, -1, 4, 2};
    if (dim == 3) cp = {0, 0, 0, 1, 3, 1, 3, -1, 2, 4, 2, 0};
    const sk::bezier<double> z(cp, dim);
    const auto ref = compute(z);
    SCOPED_TRACE("dim " + std::to_string(dim));
    compare(ref, compute(to_bspline(z)), "bspline");
    compare(ref, compute(unit_weights(to_bspline(z))), "nurbs");
    compare(ref, compute(sk::to_ppoly(z)), "ppoly");
  }
}
