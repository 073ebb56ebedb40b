// SPDX-License-Identifier: MIT
// The smoothing fit with automatic knots against SciPy 1.10's splrep / splprep (FITPACK
// curfit / parcur); data from tests/reference/generate_fit_auto.py (120 functions of degree
// 1..5 with and without weights, offsets to 1e6 and scales 1e-8..1e8, and 40 curves in 2-D
// and 3-D).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <splinekit/fit_auto.hpp>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

struct reference_case {
  std::map<std::string, std::vector<double>> f;
  int kind = 0, k = 0, dim = 0, ier = 0;
};

std::vector<reference_case> cases() {
  std::vector<reference_case> out;
  for (auto& [tag, v] : splinekit_test::read_reference("fit_auto_scipy.txt")) {
    if (tag == "case") {
      out.emplace_back();
      out.back().kind = static_cast<int>(v[0]);
      out.back().k = static_cast<int>(v[1]);
      out.back().dim = static_cast<int>(v[3]);
      out.back().ier = static_cast<int>(v[5]);
    }
    out.back().f[tag] = std::move(v);
  }
  return out;
}

splinekit::smoothing_status status_of(int ier) {
  using splinekit::smoothing_status;
  switch (ier) {
    case -2:
      return smoothing_status::polynomial;
    case -1:
      return smoothing_status::interpolating;
    case 0:
      return smoothing_status::converged;
    case 1:
      return smoothing_status::knot_budget;
    case 2:
      return smoothing_status::iteration_failed;
    default:
      return smoothing_status::iteration_limit;
  }
}

TEST(fit_auto_reference, same_knots_coefficients_and_residual_as_splrep_and_splprep) {
  const auto all = cases();
  ASSERT_EQ(all.size(), 160U);
  std::size_t curves = 0;
  for (std::size_t n = 0; n < all.size(); ++n) {
    const auto& c = all[n];
    SCOPED_TRACE("case " + std::to_string(n) + " (degree " + std::to_string(c.k) + ", dim " +
                 std::to_string(c.dim) + ")");
    const auto& x = c.f.at("x");
    const std::vector<double> w = c.f.count("w") ? c.f.at("w") : std::vector<double>{};
    const auto r = splinekit::smoothing_fit(x, c.f.at("y"), static_cast<std::size_t>(c.dim),
                                            c.f.at("s")[0], c.k, w);
    curves += c.kind;
    EXPECT_EQ(r.status, status_of(c.ier));
    // The same knot placement decisions: the same number of knots, each the same datum (or
    // midpoint of two data), so equal to rounding of the midpoint (2 ulp of |t|).
    const auto t = r.spline.knots().values();
    const auto& rt = c.f.at("t");
    ASSERT_EQ(t.size(), rt.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      EXPECT_NEAR(t[i], rt[i], 4e-16 * std::abs(rt[i])) << "knot " << i;
    // Coefficients: FITPACK's own arithmetic is followed step by step; what differs is the
    // order of a few operations (curves: the residual of part 2), which moves the converged
    // p within FITPACK's own stopping tolerance. 1e-9 of the largest coefficient (observed:
    // 0 for functions, < 1e-10 for curves).
    const auto cp = r.spline.control_points();
    const auto& rc = c.f.at("c");
    ASSERT_EQ(cp.size(), rc.size());
    double scale = 0;
    for (double v : rc) scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < cp.size(); ++i)
      EXPECT_NEAR(cp[i], rc[i], 1e-9 * scale) << "coefficient " << i;
    // The residual: FITPACK's fp to the same relative 1e-9; and (independently of FITPACK)
    // recomputed here by evaluating the spline at every datum.
    const double fp = c.f.at("fp")[0];
    EXPECT_NEAR(r.residual, fp, 1e-9 * fp + 1e-300);
    const auto& y = c.f.at("y");
    double res = 0;
    std::vector<double> v(static_cast<std::size_t>(c.dim));
    for (std::size_t i = 0; i < x.size(); ++i) {
      r.spline.eval(x[i], std::span<double>(v));
      const double wi = w.empty() ? 1.0 : w[i];
      for (std::size_t d = 0; d < v.size(); ++d) {
        const double e = wi * (v[d] - y[i * v.size() + d]);
        res += e * e;
      }
    }
    // 1e-9 relative plus a rounding floor: interpolating cases have a residual of ~0 made of
    // rounding errors, which the degree-5 collocation matrices amplify (observed 1e-13 of
    // the data's magnitude per datum; allowed 1e-12).
    double ymax = 0, wmax = 1;
    for (double q : y) ymax = std::max(ymax, std::abs(q));
    for (double q : w) wmax = std::max(wmax, q);
    const double floor = static_cast<double>(x.size()) * std::pow(1e-12 * ymax * wmax, 2);
    EXPECT_NEAR(res, r.residual, 1e-9 * r.residual + floor);
    if (r.status == splinekit::smoothing_status::converged) {
      const double s = c.f.at("s")[0];
      EXPECT_LE(std::abs(res - s), 0.001 * s + floor);  // FITPACK's tolerance on fp = s
    }
  }
  EXPECT_EQ(curves, 40U);
}

}  // namespace
