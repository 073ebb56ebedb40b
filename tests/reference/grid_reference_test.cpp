// SPDX-License-Identifier: MIT
// Gridded-data interpolation against SciPy 1.10: RectBivariateSpline(s=0) (knots,
// coefficients, values, partial derivatives, grid values), RegularGridInterpolator(method=
// 'cubic') in 2-D and 3-D, and make_interp_spline applied per axis in 3-D with mixed degrees
// and end conditions; near the origin, 1e6 from it and with badly scaled axes (1e-6 vs 1e6).
// Data from tests/reference/generate_grid.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <splinekit/grid_spline.hpp>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

using splinekit_test::max_abs;
using splinekit_test::table;

std::vector<table> load_cases() { return splinekit_test::read_cases("grid_scipy.txt"); }

splinekit::grid_spline<double> build(const table& t) {
  const auto& deg = t.at("degree");
  const auto& bc = t.at("bc");
  const auto& sl = t.at("slopes");
  std::vector<std::vector<double>> axes;
  std::vector<splinekit::grid_axis<double>> opt;
  for (std::size_t a = 0; a < deg.size(); ++a) {
    axes.push_back(t.at("axis" + std::to_string(a)));
    const auto e = static_cast<splinekit::grid_end>(static_cast<int>(bc[a]));
    opt.push_back({static_cast<int>(deg[a]), e, e, sl[2 * a], sl[2 * a + 1]});
  }
  return splinekit::interpolate_grid<double>(axes, t.at("values"), opt);
}

// Values relative to the largest reference value of that quantity (1e-12: both sides solve
// banded systems of at most 9 unknowns per line by backward-stable eliminations, and differ by
// about the systems' condition times eps. Measured (GCC 12, x86-64): below 1e-14 in 44 of the
// 48 cases; 4.5e-13 in the 3-D case with a quintic, a natural and a periodic axis on axes
// scaled 1e-6 and 1e6 (case 35), 1.7e-13 for its twin 1e6 from the origin (case 47). Derivatives
// are scaled by the axis spacings: a derivative of order k along an axis of spacing h is
// O(max |z| / h^k), and its rounding error is that times eps.
void expect_near(const std::vector<double>& got, const std::vector<double>& ref, double tol,
                 const std::string& what) {
  ASSERT_EQ(got.size(), ref.size()) << what;
  const double scale = std::max(max_abs(ref), 1e-300);
  for (std::size_t i = 0; i < ref.size(); ++i)
    EXPECT_LE(std::abs(got[i] - ref[i]), tol * scale)
        << what << " [" << i << "]: " << got[i] << " vs SciPy " << ref[i];
}

TEST(GridReference, AgreesWithScipy) {
  const auto cases = load_cases();
  ASSERT_EQ(cases.size(), 48u);
  int rbs = 0, rgi = 0, nd = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& t = cases[c];
    const std::string what = "case " + std::to_string(c);
    const auto s = build(t);
    const std::size_t n = s.ndim();
    const auto& p = t.at("points");
    std::vector<double> v(p.size() / n);
    s.eval(p, v);
    expect_near(v, t.at("d0"), 1e-12, what + " values");
    const int kind = static_cast<int>(t.at("kind")[0]);
    if (kind == 0) {
      ++rbs;
      // FITPACK's knots and coefficients themselves (C order, (nx - kx - 1) x (ny - ky - 1))
      for (std::size_t a = 0; a < 2; ++a) {
        const auto& ref = t.at("knots" + std::to_string(a));
        const auto& k = s.knots(a);
        ASSERT_EQ(k.size(), ref.size()) << what;
        for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_EQ(k[i], ref[i]) << what << " knot";
      }
      expect_near(std::vector<double>(s.coefficients().begin(), s.coefficients().end()),
                  t.at("coef"), 1e-12, what + " coefficients");
      const auto& x = t.at("axis0");
      const auto& y = t.at("axis1");
      const double hx = (x.back() - x.front()) / 8, hy = (y.back() - y.front()) / 7;
      for (const auto& [kx, ky] : {std::pair{1, 0}, {0, 1}, {1, 1}, {2, 1}}) {
        const std::string key = "dx" + std::to_string(kx) + std::to_string(ky);
        if (!t.contains(key)) continue;
        const int ord[2] = {kx, ky};
        s.eval(p, v, ord);
        // scale both to the unit spacing: the relative test of the values applies
        const double f = std::pow(hx, kx) * std::pow(hy, ky);
        std::vector<double> got(v), ref(t.at(key));
        for (auto& g : got) g *= f;
        for (auto& r : ref) r *= f;
        // derivatives lose a digit per order to cancellation in both implementations
        expect_near(got, ref, 1e-11, what + " " + key);
      }
      expect_near(s.grid({t.at("gx"), t.at("gy")}), t.at("grid"), 1e-12, what + " grid");
    } else if (kind == 1) {
      ++rgi;
    } else {
      ++nd;
      const int ord[3] = {1, 1, 1};
      s.eval(p, v, ord);
      double f = 1;
      for (std::size_t a = 0; a < 3; ++a) {
        const auto& x = t.at("axis" + std::to_string(a));
        f *= (x.back() - x.front()) / static_cast<double>(x.size() - 1);
      }
      std::vector<double> got(v), ref(t.at("d111"));
      for (auto& g : got) g *= f;
      for (auto& r : ref) r *= f;
      expect_near(got, ref, 1e-11, what + " d111");
    }
  }
  EXPECT_EQ(rbs, 24);
  EXPECT_EQ(rgi, 8);
  EXPECT_EQ(nd, 16);
}

}  // namespace
