// SPDX-License-Identifier: MIT
// Agreement with SciPy's BSpline on random cases (degrees 0-5, random non-uniform knots with
// repeated interior knots, 1-3 dimensions): values and derivatives of every order 0..p at
// random points, at every knot, on both nextafter sides of each, and at both ends of the
// domain. Data: tests/reference/data/bspline_scipy.txt, made by generate_bspline.py.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <splinekit/bspline.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

struct sample {
  double u;
  int order;
  std::vector<double> value;
};

struct reference_case {
  int id = 0, degree = 0;
  std::size_t dim = 0;
  std::vector<double> knots, coefs;
  std::vector<sample> samples;
  std::vector<sample> quirks;  // SciPy's raw value at t_n on an empty interval (see generator)
};

std::vector<reference_case> load() {
  std::vector<reference_case> cases;
  for (const auto& [tag, v] : splinekit_test::read_reference("bspline_scipy.txt")) {
    if (tag == "case") {  // case id degree dim #knots #coefficients
      cases.emplace_back();
      cases.back().id = static_cast<int>(v.at(0));
      cases.back().degree = static_cast<int>(v.at(1));
      cases.back().dim = static_cast<std::size_t>(v.at(2));
    } else if (tag == "knots" || tag == "coefs") {
      (tag == "knots" ? cases.back().knots : cases.back().coefs) = v;
    } else if (tag == "eval" || tag == "quirk") {  // eval u order value...
      sample e{v.at(0), static_cast<int>(v.at(1)), std::vector<double>(v.begin() + 2, v.end())};
      (tag == "eval" ? cases.back().samples : cases.back().quirks).push_back(std::move(e));
    }
  }
  return cases;
}

TEST(bspline_reference, agrees_with_scipy_bspline_to_1e_12_relative) {
  const auto cases = load();
  ASSERT_EQ(cases.size(), 60U) << "missing " SPLINEKIT_REFERENCE_DIR "/bspline_scipy.txt?";
  double worst = 0;
  std::size_t compared = 0;
  for (const auto& rc : cases) {
    SCOPED_TRACE("case " + std::to_string(rc.id) + ", degree " + std::to_string(rc.degree));
    const splinekit::bspline<double> c(rc.degree, rc.knots, rc.coefs, rc.dim);
    // Relative to the data's scale: per derivative order, the largest |C^(k)| SciPy reports
    // for the case (so a derivative that happens to be near zero at one point is not held to
    // a relative bound it cannot meet; both libraries round at that scale).
    std::vector<double> scale(static_cast<std::size_t>(rc.degree) + 1, 0.0);
    for (const auto& e : rc.samples)
      for (double v : e.value)
        scale[static_cast<std::size_t>(e.order)] =
            std::max(scale[static_cast<std::size_t>(e.order)], std::abs(v));
    for (const auto& e : rc.samples) {
      const auto got = c.derivative(e.u, e.order);
      ASSERT_EQ(got.size(), e.value.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        const double s = std::max(scale[static_cast<std::size_t>(e.order)], 1e-300);
        const double rel = std::abs(got[i] - e.value[i]) / s;
        worst = std::max(worst, rel);
        EXPECT_LE(rel, 1e-12) << "u = " << e.u << " (domain [" << c.domain().lo << ", "
                              << c.domain().hi << "]), order " << e.order << ": " << got[i]
                              << " vs SciPy " << e.value[i];
        ++compared;
      }
    }
  }
  std::cout << "[ measure  ] " << compared
            << " values; max relative difference to SciPy = " << worst << "\n";
}

TEST(bspline_reference, right_end_matches_scipy_at_the_last_knot_of_the_domain) {
  // At x == t_n splinekit uses the last non-empty span (a left-hand limit); so does SciPy
  // unless t_{n-1} == t_n, where SciPy picks the empty interval n - 1 and returns 0 (or
  // garbage derivatives). For those the reference is SciPy on the last non-empty span alone
  // (see generate_bspline.py). A clamped curve ends exactly at its last control point.
  std::size_t checked = 0, quirks = 0;
  for (const auto& rc : load()) {
    for (const auto& q : rc.quirks) {
      EXPECT_EQ(q.u, rc.knots[rc.coefs.size() / rc.dim]);  // only ever at t_n
      ++quirks;
    }
    const splinekit::bspline<double> c(rc.degree, rc.knots, rc.coefs, rc.dim);
    const double hi = c.domain().hi;
    for (const auto& e : rc.samples) {
      if (e.u != hi || e.order != 0) continue;
      const auto got = c(hi);
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_NEAR(got[i], e.value[i], 1e-12 * 5) << "case " << rc.id;  // |c| <= 5
        if (c.knots().is_clamped()) {
          EXPECT_EQ(got[i], rc.coefs[rc.coefs.size() - rc.dim + i]) << "case " << rc.id;
        }
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 60U);
  EXPECT_GT(quirks, 0U);  // the data set does exercise SciPy's empty last interval
  std::cout << "[ measure  ] " << checked << " right ends checked, " << quirks
            << " of them where SciPy itself returns the empty interval's value\n";
}

}  // namespace
