// SPDX-License-Identifier: MIT
// basis_values against SciPy on random knot vectors (degrees 0-6, spacings over 8 decades,
// repeated knots, knots shifted up to 1e9): BSpline.design_matrix for the values and
// BSpline(t, I, k)(x, nu) for every derivative order. Data: data/basis_scipy.txt, made by
// generate_basis.py. Values agree to a few ulps of 1 (their sum); derivatives to a few ulps of
// the row's largest magnitude.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bspline.hpp>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

struct row {
  double u;
  int order;  // -1: design_matrix
  std::vector<double> values;
};

struct reference_case {
  int id = 0, degree = 0;
  std::vector<double> knots;
  std::vector<row> rows;
};

std::vector<reference_case> load() {
  std::vector<reference_case> cases;
  for (const auto& line : splinekit_test::read_reference("basis_scipy.txt")) {
    const auto& v = line.values;
    if (line.tag == "case") {
      cases.emplace_back();
      cases.back().id = static_cast<int>(v.at(0));
      cases.back().degree = static_cast<int>(v.at(1));
    } else if (line.tag == "knots") {
      cases.back().knots = v;
    } else if (line.tag == "at") {
      cases.back().rows.push_back(
          {v.at(0), static_cast<int>(v.at(1)), std::vector<double>(v.begin() + 2, v.end())});
    }
  }
  return cases;
}

TEST(basis_reference, agrees_with_scipy_to_a_few_ulps) {
  const auto cases = load();
  ASSERT_EQ(cases.size(), 40U);
  constexpr double eps = std::numeric_limits<double>::epsilon();
  std::size_t checked = 0;
  double worst_value = 0, worst_derivative = 0;  // in ulps of the row's scale
  for (const auto& c : cases) {
    const std::span<const double> t(c.knots);
    for (const auto& r : c.rows) {
      const int k = std::max(r.order, 0);
      const auto got = splinekit::basis_values(t, c.degree, r.u, k);
      ASSERT_EQ(got.size(), r.values.size()) << "case " << c.id;
      double scale = 0;
      for (const double v : r.values) scale = std::max(scale, std::abs(v));
      scale = std::max(scale, k == 0 ? 1.0 : 0.0);
      for (std::size_t i = 0; i < got.size(); ++i) {
        const double ulps = std::abs(got[i] - r.values[i]) / (eps * std::max(scale, 1e-300));
        (k == 0 ? worst_value : worst_derivative) =
            std::max(k == 0 ? worst_value : worst_derivative, ulps);
        // Values: 4 ulps of 1. Derivatives: 16 ulps of the largest in the row (each order
        // divides by knot differences, and the two recursions round differently).
        EXPECT_LE(ulps, k == 0 ? 4.0 : 16.0)
            << "case " << c.id << " degree " << c.degree << " u = " << r.u << " order " << r.order
            << " B_" << i << ": " << got[i] << " vs SciPy " << r.values[i];
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000U);
  RecordProperty("worst_value_ulps", std::to_string(worst_value));
  RecordProperty("worst_derivative_ulps", std::to_string(worst_derivative));
}

}  // namespace
