// SPDX-License-Identifier: MIT
// integral, antiderivative, solve and roots against SciPy 1.10 (data/calculus_scipy.txt, made by
// generate_calculus.py): BSpline.integrate, FITPACK's splint and sproot, BSpline.antiderivative,
// PPoly.integrate and PPoly.solve on random B-splines and piecewise polynomials, some shifted
// by 1e6 and some scaled by 1e-8 .. 1e8.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <splinekit/bspline.hpp>
#include <splinekit/calculus.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

struct calculus_case {
  std::string kind;  // "bspline" or "ppoly"
  int id = 0, degree = 0;
  std::vector<double> knots, coefs;
  std::vector<std::vector<double>> integrals, splints, antiders, solves;
  std::size_t quirks = 0;  // reference lines that hold quad's value (SciPy's was off)
  std::vector<double> sproot;
  bool has_sproot = false;
};

std::vector<calculus_case> load() {
  std::vector<calculus_case> cases;
  for (const auto& line : splinekit_test::read_reference("calculus_scipy.txt")) {
    const auto& v = line.values;
    if (line.tag == "bspline" || line.tag == "ppoly") {
      cases.emplace_back();
      cases.back().kind = line.tag;
      cases.back().id = static_cast<int>(v.at(0));
      cases.back().degree = static_cast<int>(v.at(1));  // ppoly: the order
    } else if (line.tag == "knots" || line.tag == "breaks") {
      cases.back().knots = v;
    } else if (line.tag == "coefs") {
      cases.back().coefs = v;
    } else if (line.tag == "quirk") {
      ++cases.back().quirks;
    } else if (line.tag == "integral") {
      cases.back().integrals.push_back(v);
    } else if (line.tag == "splint") {
      cases.back().splints.push_back(v);
    } else if (line.tag == "antider") {
      cases.back().antiders.push_back(v);
    } else if (line.tag == "solve") {
      cases.back().solves.push_back(v);
    } else if (line.tag == "sproot") {
      cases.back().sproot = v;
      cases.back().has_sproot = true;
    }
  }
  return cases;
}

// The scale of a B-spline's integrals: sum |c_i| (t_{i+p+1} - t_i) / (p + 1) = int |B-coefs|,
// an upper bound of |integral| over any sub-interval.
double bspline_scale(const calculus_case& c) {
  double s = 0;
  const auto p = static_cast<std::size_t>(c.degree);
  for (std::size_t i = 0; i < c.coefs.size(); ++i)
    s += std::abs(c.coefs[i]) * (c.knots[i + p + 1] - c.knots[i]) / static_cast<double>(p + 1);
  return s;
}

double ppoly_scale(const calculus_case& c) {
  double s = 0;
  const auto ord = static_cast<std::size_t>(c.degree);
  for (std::size_t k = 0; k + 1 < c.knots.size(); ++k) {
    const double h = c.knots[k + 1] - c.knots[k];
    double hj = h;
    for (std::size_t j = 0; j < ord; ++j, hj *= h) s += std::abs(c.coefs[k * ord + j]) * hj;
  }
  return s;
}

TEST(calculus_reference, bspline_integrals_and_antiderivatives_agree_with_scipy) {
  const auto cases = load();
  std::size_t checked = 0, bsplines = 0, quirks = 0;
  for (const auto& c : cases) {
    if (c.kind != "bspline") continue;
    ++bsplines;
    const splinekit::bspline<double> s(c.degree, c.knots, c.coefs, 1);
    // SciPy integrates by evaluating its antiderivative, splinekit by the pieces' Bézier means:
    // both are sums of O(pieces) terms of the integral's scale, each rounded to a few ulps;
    // 256 eps of the scale is that with room for the degree-6 de Boor steps of SciPy's side.
    // Where SciPy returned nan (`quirk` lines) the reference is quad's: good to 1e-13 of the
    // scale near the origin, 1e-10 at 1e6 offsets (its nodes round to ulps of 1e6): 1e-9.
    const double tol = (c.quirks > 0 ? 1e-9 : 256 * eps) * bspline_scale(c);
    quirks += c.quirks;
    for (const auto& r : c.integrals) {
      EXPECT_NEAR(splinekit::integral(s, r[0], r[1])[0], r[2], tol)
          << "case " << c.id << " integrate(" << r[0] << ", " << r[1] << ")";
      ++checked;
    }
    for (const auto& r : c.splints) {
      EXPECT_NEAR(splinekit::integral(s, r[0], r[1])[0], r[2], tol)
          << "case " << c.id << " splint(" << r[0] << ", " << r[1] << ")";
      ++checked;
    }
    const auto f = splinekit::antiderivative(s);
    EXPECT_EQ(f.degree(), c.degree + 1);
    for (const auto& r : c.antiders) {
      EXPECT_NEAR(f(r[0])[0], r[1], tol) << "case " << c.id << " antiderivative at " << r[0];
      ++checked;
    }
    if (c.has_sproot) {
      const auto got = splinekit::roots(s).roots;
      ASSERT_EQ(got.size(), c.sproot.size()) << "case " << c.id;
      const double width = s.domain().length();
      // FITPACK's fpcuro solves each span's cubic in closed form: accurate to about 1e-12 of
      // the span; splinekit's roots are bracketed to the spacing of doubles.
      for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_NEAR(got[i], c.sproot[i], 1e-10 * width) << "case " << c.id << " root " << i;
      checked += got.size();
    }
  }
  EXPECT_EQ(bsplines, 60U);
  EXPECT_LT(quirks, 40U);  // 14 with the committed data
  EXPECT_GT(checked, 1000U);
}

TEST(calculus_reference, ppoly_integrals_and_solve_agree_with_scipy) {
  const auto cases = load();
  std::size_t checked = 0, ppolys = 0;
  for (const auto& c : cases) {
    if (c.kind != "ppoly") continue;
    ++ppolys;
    const splinekit::ppoly<double> s(c.knots, c.coefs, static_cast<std::size_t>(c.degree), 1);
    const double tol = 256 * eps * ppoly_scale(c);
    for (const auto& r : c.integrals) {
      EXPECT_NEAR(splinekit::integral(s, r[0], r[1])[0], r[2], tol)
          << "case " << c.id << " integrate(" << r[0] << ", " << r[1] << ")";
      ++checked;
    }
    for (const auto& r : c.solves) {
      const double y = r[0];
      const std::vector<double> want(r.begin() + 1, r.end());
      const auto got = splinekit::solve(s, y).roots;
      ASSERT_EQ(got.size(), want.size()) << "case " << c.id << " solve(" << y << ")";
      for (std::size_t i = 0; i < got.size(); ++i) {
        // SciPy's roots are companion-matrix eigenvalues, good to about 1e-10 of the piece
        // for the simple roots of these random cases (no planted multiple roots here).
        const std::size_t k = s.find_segment(got[i]);
        const double h = s.breakpoints()[k + 1] - s.breakpoints()[k];
        EXPECT_NEAR(got[i], want[i], 1e-8 * h) << "case " << c.id << " y = " << y << " root " << i;
      }
      checked += got.size() + 1;
    }
  }
  EXPECT_EQ(ppolys, 60U);
  EXPECT_GT(checked, 500U);
}

}  // namespace
