// SPDX-License-Identifier: MIT
// B-spline curve properties on seeded random curves (uniform, clamped, non-uniform knots,
// interior knots of multiplicity 1..p+1, degrees 0-7, 1-D to 4-D; the seed is printed on
// failure): convex hull, affine invariance, local support, continuity C^{p-k} at a knot of
// multiplicity k with a measured jump in derivative p-k+1, the shape-preserving operations
// (insertion, refinement, elevation, Bezier extraction, splitting), removal undoing
// insertion, derivative curve vs derivatives, de Boor vs the basis sum, closed curves.
// A few cases run in exact rational arithmetic, where every comparison is ==.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

#include "random_spline.hpp"

namespace {

using splinekit::rational;
using splinekit_test::knots_of;
using splinekit_test::make_case;
using splinekit_test::random_case;
using splinekit_test::sample_params;
using splinekit_test::to_reals;

constexpr std::uint32_t seeds = 250;
constexpr double eps = std::numeric_limits<double>::epsilon();

template <class Real>
splinekit::bspline<Real> curve_of(const random_case& c) {
  return splinekit::bspline<Real>(knots_of<Real>(c), to_reals<Real>(c.points64), c.dim);
}

double max_abs(std::span<const double> v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// The largest error seen per check, in units of eps * scale, printed at the end.
struct worst_seen {
  const char* what;
  std::map<std::string, double> by_kind{};
  ~worst_seen() {
    for (const auto& [k, v] : by_kind)
      std::cout << "[ measure  ] " << what << " / " << k << ": max error = " << v
                << " eps*max|P|\n";
  }
  void add(double err, double scale, const std::string& kind = "all") {
    by_kind[kind] = std::max(by_kind[kind], err / (eps * scale));
  }
};

// Left limit of the derivatives 0..n at u (a knot inside the domain): the polynomial of the
// last non-empty span left of u, evaluated at its right end.
std::vector<double> left_derivatives(const splinekit::bspline<double>& c, double u, int n) {
  const auto& t = c.knots();
  const std::size_t k = t.find_span(std::nextafter(u, -std::numeric_limits<double>::infinity()));
  const auto p = static_cast<std::size_t>(c.degree());
  const std::size_t w = p + 1, dim = c.dim();
  std::vector<double> ders((static_cast<std::size_t>(n) + 1) * w),
      out((static_cast<std::size_t>(n) + 1) * dim);
  splinekit::basis_derivatives(t, k, u, n, std::span<double>(ders));
  for (std::size_t d = 0; d <= static_cast<std::size_t>(n); ++d)
    for (std::size_t cc = 0; cc < dim; ++cc)
      for (std::size_t j = 0; j <= p; ++j)
        out[d * dim + cc] += ders[d * w + j] * c.control_points()[(k - p + j) * dim + cc];
  return out;
}

// Scale of the k-th derivative: max|P| p!/(p-k)! / h^k with h >= 1/16 the smallest span.
double derivative_scale(int p, int k, double pmax) {
  double s = std::max(pmax, 1.0);
  for (int j = 0; j < k; ++j) s *= 2 * 16.0 * std::max(p - j, 1);
  return s;
}

TEST(bspline_property, convex_hull_and_de_boor_equals_basis_sum) {
  worst_seen w{"de Boor vs basis sum"};
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    const auto rc = make_case(seed);
    SCOPED_TRACE(rc.describe());
    const auto c = curve_of<double>(rc);
    const auto p = static_cast<std::size_t>(rc.degree);
    const double pmax = max_abs(c.control_points());
    std::vector<double> n(p + 1);
    for (const double u : sample_params(c.knots(), seed, 30)) {
      const auto v = c(u);
      const std::size_t k = c.knots().find_span(u);
      splinekit::basis_functions(c.knots(), k, u, std::span<double>(n));
      for (std::size_t cc = 0; cc < rc.dim; ++cc) {
        double lo = 1e300, hi = -1e300, sum = 0;
        for (std::size_t j = 0; j <= p; ++j) {
          const double x = c.control_point(k - p + j)[cc];
          lo = std::min(lo, x);
          hi = std::max(hi, x);
          sum += n[j] * x;
        }
        // Convex combinations of p + 1 points: each of the p levels rounds by about eps.
        const double tol = 4 * static_cast<double>(p + 1) * eps * pmax;
        EXPECT_GE(v[cc], lo - tol) << "u = " << u;
        EXPECT_LE(v[cc], hi + tol) << "u = " << u;
        // de Boor and the basis sum differ by O(p * eps * max|P|).
        w.add(std::abs(v[cc] - sum), pmax);
        EXPECT_NEAR(v[cc], sum, 4 * static_cast<double>((p + 1) * (p + 1)) * eps * pmax);
      }
    }
  }
}

TEST(bspline_property, affine_invariance) {
  worst_seen w{"affine invariance"};
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    const auto rc = make_case(seed);
    SCOPED_TRACE(rc.describe());
    const auto c = curve_of<double>(rc);
    std::mt19937 rng(seed + 7);
    std::uniform_int_distribution<int> dist(-16, 16);
    const std::size_t d = rc.dim;
    std::vector<double> a(d * d), b(d);
    for (auto& x : a) x = dist(rng) / 8.0;
    for (auto& x : b) x = dist(rng);
    std::vector<double> moved;
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t r = 0; r < d; ++r) {
        double s = b[r];
        for (std::size_t cc = 0; cc < d; ++cc) s += a[r * d + cc] * c.control_point(i)[cc];
        moved.push_back(s);
      }
    const splinekit::bspline<double> m(c.knots(), moved, d);
    const double scale = max_abs(moved) + 2 * static_cast<double>(d) * max_abs(c.control_points());
    for (const double u : sample_params(c.knots(), seed, 20)) {
      const auto v = c(u), mv = m(u);
      for (std::size_t r = 0; r < d; ++r) {
        double s = b[r];
        for (std::size_t cc = 0; cc < d; ++cc) s += a[r * d + cc] * v[cc];
        // Both sides are O(p + dim) roundings of values bounded by `scale`.
        w.add(std::abs(s - mv[r]), scale);
        EXPECT_NEAR(s, mv[r],
                    8 * static_cast<double>(rc.degree + 1 + static_cast<int>(d)) * eps * scale)
            << "u = " << u;
      }
    }
  }
}

TEST(bspline_property, local_support) {
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    const auto rc = make_case(seed);
    SCOPED_TRACE(rc.describe());
    const auto c = curve_of<double>(rc);
    const auto p = static_cast<std::size_t>(rc.degree);
    const std::size_t i = seed % c.size();
    std::vector<double> cp(c.control_points().begin(), c.control_points().end());
    for (std::size_t cc = 0; cc < rc.dim; ++cc) cp[i * rc.dim + cc] += 1000;
    const splinekit::bspline<double> m(c.knots(), cp, rc.dim);
    const auto& t = c.knots();
    for (const double u : sample_params(t, seed, 30)) {
      const std::size_t k = t.find_span(u);
      if (i + p >= k && i <= k) continue;  // P_i is active here
      EXPECT_EQ(c(u), m(u)) << "u = " << u << " outside the support of P_" << i;  // exact
    }
  }
}

TEST(bspline_property, continuity_at_a_knot_of_multiplicity_k_and_the_jump_above) {
  int knots_checked = 0;
  double min_relative_jump = 1e300;
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    const auto rc = make_case(seed);
    SCOPED_TRACE(rc.describe());
    const auto c = curve_of<double>(rc);
    const int p = rc.degree;
    const double pmax = max_abs(c.control_points());
    const auto d = c.domain();
    const std::size_t dim = rc.dim;
    for (const double x : c.knots().breakpoints()) {
      if (!(d.lo < x && x < d.hi)) continue;
      const int s = static_cast<int>(c.knots().multiplicity(x));
      const int smooth = p - s;  // C^{p-s}; -1 means the value may jump
      const int jump_order = smooth + 1;
      std::vector<double> right((static_cast<std::size_t>(jump_order) + 1) * dim);
      c.derivatives(x, jump_order, right);
      const auto left = left_derivatives(c, x, jump_order);
      for (int k = 0; k <= smooth; ++k)
        for (std::size_t cc = 0; cc < dim; ++cc) {
          // Left and right k-th derivatives: each O(p^2) roundings of the derivative's scale.
          const double tol = 8 * (p + 1) * (p + 1) * eps * derivative_scale(p, k, pmax);
          EXPECT_NEAR(left[static_cast<std::size_t>(k) * dim + cc],
                      right[static_cast<std::size_t>(k) * dim + cc], tol)
              << "derivative " << k << " at knot " << x << " of multiplicity " << s;
        }
      // The next derivative jumps. For random points the jump is of the size of the derivative
      // itself; rounding in it is about eps 2^p times that (A2.3's alternating coefficients
      // cancel), so a jump above 1e-6 of the derivative's size is a real one.
      double jump = 0, size = 0;
      for (std::size_t cc = 0; cc < dim; ++cc) {
        const double l = left[static_cast<std::size_t>(jump_order) * dim + cc];
        const double r = right[static_cast<std::size_t>(jump_order) * dim + cc];
        jump = std::max(jump, std::abs(l - r));
        size = std::max({size, std::abs(l), std::abs(r)});
      }
      min_relative_jump = std::min(min_relative_jump, jump / size);
      EXPECT_GT(jump, 1e-6 * size)
          << "no jump in derivative " << jump_order << " at knot " << x << " of multiplicity " << s;
      ++knots_checked;
    }
  }
  EXPECT_GT(knots_checked, 300);
  std::cout << "[ measure  ] " << knots_checked
            << " knots; smallest relative jump above C^{p-k}: " << min_relative_jump << "\n";
}

// Every shape-preserving operation, checked on the same samples.
template <class Real>
void check_operations(const random_case& rc, double tol_factor, worst_seen* w) {
  const auto c = curve_of<Real>(rc);
  const auto p = static_cast<std::size_t>(rc.degree);
  const auto d = c.domain();
  const auto params = sample_params(c.knots(), rc.seed, 16);
  std::mt19937 rng(rc.seed * 3 + 1);
  auto inside = [&] {
    const int k = std::uniform_int_distribution<int>(1, 1023)(rng);
    return d.lo + (d.hi - d.lo) * splinekit::detail::from_int<Real>(k) / Real(1024);
  };
  double pmax = 0;
  for (const auto& x : c.control_points()) pmax = std::max(pmax, std::abs(static_cast<double>(x)));
  auto same = [&](const std::vector<Real>& a, const std::vector<Real>& b, const char* what,
                  const Real& u) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if constexpr (splinekit::is_exact_v<Real>) {
        EXPECT_EQ(a[i], b[i]) << what << " at u = " << u.to_string();
      } else {
        const double err = std::abs(static_cast<double>(a[i] - b[i]));
        if (w) w->add(err, pmax, what);
        EXPECT_LE(err, tol_factor * static_cast<double>((p + 1) * (p + 1)) *
                           std::numeric_limits<Real>::epsilon() * pmax)
            << what << " at u = " << u;
      }
    }
  };
  // Insertion of a new knot several times, and of an existing knot up to p + 1.
  const Real a = inside();
  const std::size_t times = 1 + rc.seed % (p + 1 - std::min(p, c.knots().multiplicity(a)));
  const auto ins = c.insert_knot(a, std::min(times, p + 1 - c.knots().multiplicity(a)));
  // Refinement with a handful of knots (repeats allowed, any order).
  std::vector<Real> extra{inside(), inside(), inside()};
  std::vector<Real> ok_extra;
  for (const auto& x : extra)
    if (c.knots().multiplicity(x) +
            static_cast<std::size_t>(std::count(ok_extra.begin(), ok_extra.end(), x)) <
        p + 1)
      ok_extra.push_back(x);
  const auto ref = c.refine(ok_extra);
  const auto el = c.elevate(1 + rc.seed % 2);
  EXPECT_EQ(el.degree(), rc.degree + 1 + static_cast<int>(rc.seed % 2));
  const auto segs = c.bezier_segments();
  const Real s = inside();
  const auto [left, right] = c.split(s);
  for (const auto& u : params) {
    const auto v = c(u);
    same(ins(u), v, "insert_knot", u);
    same(ref(u), v, "refine", u);
    same(el(u), v, "elevate", u);
    same(u < s ? left(u) : right(u), v, "split", u);
    // Bezier extraction: the segment whose half-open interval holds u (the last at the end).
    for (std::size_t j = 0; j < segs.size(); ++j) {
      const auto& iv = segs[j].range;
      const auto& pts = segs[j].control_points;
      if (!(iv.lo <= u && (u < iv.hi || j + 1 == segs.size()))) continue;
      const splinekit::bezier<Real> b(pts, rc.dim);
      same(b((u - iv.lo) / (iv.hi - iv.lo)), v, "bezier segment", u);
      break;
    }
  }
  // The Bezier segments tile the domain.
  EXPECT_EQ(segs.front().range.lo, d.lo);
  EXPECT_EQ(segs.back().range.hi, d.hi);
  // Removing what was inserted gives back the curve.
  const std::size_t inserted = ins.size() - c.size();
  if (inserted > 0) {
    // Tiller's discrepancy for a truly removable knot is rounding amplified by the division
    // by alpha: measured up to ~6000 eps max|P| in double. 1e5 eps (max|P| + 1) only decides
    // feasibility; the points that come back are then checked at the tolerance of `same`.
    // Exact types must remove exactly (tolerance 0).
    Real tol(0);
    if constexpr (!splinekit::is_exact_v<Real>)
      tol = static_cast<Real>(1e5 * (pmax + 1)) * std::numeric_limits<Real>::epsilon();
    const auto back = ins.remove_knot(a, inserted, tol);
    EXPECT_EQ(back.removed, inserted);
    EXPECT_EQ(back.curve.knots(), c.knots());
    ASSERT_EQ(back.curve.size(), c.size());
    same(std::vector<Real>(back.curve.control_points().begin(), back.curve.control_points().end()),
         std::vector<Real>(c.control_points().begin(), c.control_points().end()),
         "removal after insertion", a);
  }
  // The derivative curve agrees with derivatives() for every order up to p + 1.
  for (int k = 1; k <= rc.degree + 1; ++k) {
    const auto dc = c.derivative_curve(k);
    for (const auto& u : params) {
      const auto got = dc(u), want = c.derivative(u, k);
      for (std::size_t i = 0; i < got.size(); ++i) {
        if constexpr (splinekit::is_exact_v<Real>) {
          EXPECT_EQ(got[i], want[i]) << "derivative_curve(" << k << ") at " << u.to_string();
        } else {
          // Both round O(p^2) times at the k-th derivative's scale.
          EXPECT_NEAR(static_cast<double>(got[i]), static_cast<double>(want[i]),
                      64 * static_cast<double>((p + 1) * (p + 1)) *
                          std::numeric_limits<Real>::epsilon() *
                          derivative_scale(rc.degree, k, pmax))
              << "derivative_curve(" << k << ") at " << u;
        }
      }
    }
  }
}

TEST(bspline_property, operations_leave_the_curve_unchanged_double) {
  worst_seen w{"insert/refine/elevate/split/extract/remove (double)"};
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    const auto rc = make_case(seed);
    SCOPED_TRACE(rc.describe());
    // Elevation goes through Bezier extraction, elevation and knot removal: the longest chain,
    // with O(p^2) roundings at the points' scale (measured <= 15 eps max|P|). Knot removal
    // divides by alpha and 1 - alpha, which amplifies rounding (measured <= 620 eps max|P|
    // at p = 7). 64 (p + 1)^2 eps max|P| covers both.
    check_operations<double>(rc, 64, &w);
  }
}

TEST(bspline_property, operations_leave_the_curve_unchanged_float) {
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const auto rc = make_case(seed, 0, 5);
    SCOPED_TRACE(rc.describe());
    check_operations<float>(rc, 64, nullptr);  // same reasoning, float epsilon
  }
}

TEST(bspline_property, operations_are_exact_in_rational_arithmetic) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const auto rc = make_case(seed, 0, 4, 2);
    SCOPED_TRACE(rc.describe());
    check_operations<rational>(rc, 0, nullptr);
  }
}

TEST(bspline_property, closed_curves_are_c_p_minus_1_where_they_close) {
  for (std::uint32_t seed = 1; seed <= 80; ++seed) {
    std::mt19937 rng(seed);
    const int p = 1 + static_cast<int>(seed % 7);
    const std::size_t dim = 1 + seed % 3;
    const std::size_t m = static_cast<std::size_t>(std::max(2, p)) + seed % 5;
    std::vector<double> pts(m * dim);
    for (auto& x : pts) x = std::uniform_int_distribution<int>(-640, 640)(rng) / 64.0;
    SCOPED_TRACE("seed = " + std::to_string(seed) + ", degree " + std::to_string(p));
    const auto c = splinekit::bspline<double>::closed(p, pts, dim, -1.0, 2.0);
    const double pmax = max_abs(pts);
    const auto d = c.domain();
    std::vector<double> lo(static_cast<std::size_t>(p) * dim), hi(lo.size());
    c.derivatives(d.lo, p - 1, lo);  // right-hand limits at the start
    c.derivatives(d.hi, p - 1, hi);  // left-hand limits at the end
    // Uniform knots of spacing h = 3/m: the k-th derivative has scale max|P| (p m / 3)^k.
    for (int k = 0; k < p; ++k) {
      const double scale = pmax * std::pow(p * static_cast<double>(m) / 3, k) + 1;
      for (std::size_t cc = 0; cc < dim; ++cc)
        EXPECT_NEAR(lo[static_cast<std::size_t>(k) * dim + cc],
                    hi[static_cast<std::size_t>(k) * dim + cc],
                    16 * (p + 1) * (p + 1) * eps * scale)
            << "derivative " << k;
    }
  }
}

}  // namespace
