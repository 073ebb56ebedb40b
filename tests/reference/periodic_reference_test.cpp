// SPDX-License-Identifier: MIT
// Periodic interpolation against SciPy 1.10's make_interp_spline(bc_type='periodic') and
// periodic least squares against a dense numpy lstsq of the periodic design matrix, k = 1..5,
// near and far from the origin and badly scaled; data from tests/reference/generate_periodic.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <splinekit/periodic.hpp>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

using splinekit_test::max_abs;
using splinekit_test::table;

std::vector<table> load_cases() { return splinekit_test::read_cases("periodic_scipy.txt"); }

// Values and derivatives 1, 2 at the case's parameters (inside and up to two periods outside
// the domain, boundary::periodic) against the reference, relative to the largest reference
// value of that derivative order (a derivative crossing zero is not judged relative to ~0).
void expect_values(const splinekit::bspline<double>& s, const table& t, double tol,
                   const std::string& what) {
  const auto& u = t.at("eval");
  const auto dim = static_cast<std::size_t>(t.at("ydim")[0]);
  const auto dom = s.domain();
  const double big = std::max(std::abs(dom.lo), std::abs(dom.hi));
  std::vector<double> out(4 * dim);
  for (int d = 0; d <= 2; ++d) {
    const auto& ref = t.at("d" + std::to_string(d));
    const double scale = std::max(max_abs(ref), 1e-300);
    // Outside the domain SciPy wraps by t_k + (u - t_k) % T and splinekit by fmod (both to
    // within ~2 ulps of max(|lo|, |hi|)): the parameters may differ by 4 ulps there, which
    // moves the value by up to that times the next derivative (bounded by twice its largest
    // value at the evaluation points).
    double slope = 0;
    for (double v : u) {
      s.derivatives(v, 3, out, splinekit::boundary::periodic);
      for (std::size_t c = 0; c < dim; ++c)
        slope = std::max(slope, 2 * std::abs(out[static_cast<std::size_t>(d + 1) * dim + c]));
    }
    for (std::size_t i = 0; i < u.size(); ++i) {
      const bool inside = dom.lo <= u[i] && u[i] < dom.hi;
      const double wrap = inside ? 0.0 : slope * 4 * 2.220446049250313e-16 * big;
      s.derivatives(u[i], 2, out, splinekit::boundary::periodic);
      for (std::size_t c = 0; c < dim; ++c)
        EXPECT_NEAR(out[static_cast<std::size_t>(d) * dim + c], ref[i * dim + c],
                    tol * scale + wrap)
            << what << ": derivative " << d << " at u = " << u[i] << " coordinate " << c;
    }
  }
}

TEST(periodic_reference, interpolation_matches_make_interp_spline) {
  int count = 0;
  const auto cases = load_cases();
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const auto& t = cases[ci];
    if (t.at("kind")[0] != 0) continue;
    ++count;
    const int k = static_cast<int>(t.at("degree")[0]);
    const auto dim = static_cast<std::size_t>(t.at("ydim")[0]);
    const auto s = splinekit::interpolate_periodic<double>(t.at("x"), t.at("y"), dim, k);
    const std::string what = "case " + std::to_string(ci) + " (k = " + std::to_string(k) + ")";
    if (k >= 2) {
      // SciPy's knots bit for bit: the same operations (_periodic_knots) in the same order.
      const auto& knots = t.at("knots");
      ASSERT_EQ(s.knots().size(), knots.size()) << what;
      for (std::size_t i = 0; i < knots.size(); ++i)
        EXPECT_EQ(s.knots()[i], knots[i]) << what << ": knot " << i;
      // Coefficients: both solve the same cyclic system (SciPy by Woodbury, splinekit by a
      // bordered band LU), backward stable; the collocation matrices here (spacing ratios
      // below 7.5, degree <= 5) have condition numbers below ~1e3, so 1e-13 relative to the
      // largest coefficient covers both roundings (measured on this data: 1.3e-15).
      const auto& coef = t.at("coef");
      const auto cp = s.control_points();
      ASSERT_EQ(cp.size(), coef.size()) << what;
      const double scale = max_abs(coef);
      for (std::size_t i = 0; i < coef.size(); ++i)
        EXPECT_NEAR(cp[i], coef[i], 1e-13 * scale) << what << ": coefficient " << i;
    }
    // Values: the same 1e-12, relative to each derivative order's scale.
    expect_values(s, t, 1e-12, what);
  }
  EXPECT_EQ(count, 90);
}

TEST(periodic_reference, fit_matches_dense_lstsq) {
  int count = 0;
  const auto cases = load_cases();
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const auto& t = cases[ci];
    if (t.at("kind")[0] != 1) continue;
    ++count;
    const int k = static_cast<int>(t.at("degree")[0]);
    const auto dim = static_cast<std::size_t>(t.at("ydim")[0]);
    const auto s = splinekit::fit_periodic<double>(t.at("x"), t.at("y"), dim, t.at("breakpoints"),
                                                   k, t.at("weights"));
    const std::string what = "case " + std::to_string(ci) + " (k = " + std::to_string(k) + ")";
    // The normal equations square the design matrix's condition number (here below ~1e2:
    // 40 data over at most 12 spans), and lstsq solves by SVD: 1e-12 relative to the largest
    // coefficient leaves room for cond^2 eps plus the different summation orders (measured on
    // this data: 1.9e-14).
    const auto& coef = t.at("coef");
    const auto cp = s.control_points();
    const double scale = max_abs(coef);
    for (std::size_t i = 0; i < coef.size(); ++i)
      EXPECT_NEAR(cp[i], coef[i], 1e-12 * scale) << what << ": coefficient " << i;
    expect_values(s, t, 1e-11, what);
  }
  EXPECT_EQ(count, 45);
}

}  // namespace
