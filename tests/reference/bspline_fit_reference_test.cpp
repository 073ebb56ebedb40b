// SPDX-License-Identifier: MIT
// B-spline interpolation and least squares against SciPy 1.10 (make_interp_spline,
// make_lsq_spline); data from tests/reference/generate_bspline_fit.py.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <splinekit/fit.hpp>
#include <splinekit/interpolate.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

using table = std::multimap<std::string, std::vector<double>>;

table load(const std::string& name) {
  table t;
  for (auto& [tag, v] : splinekit_test::read_reference(name + ".txt")) t.emplace(tag, std::move(v));
  return t;
}
const std::vector<double>& get(const table& t, const std::string& k) { return t.find(k)->second; }

// Relative agreement: |a - b| <= tol * max(1, scale of that derivative's reference values).
// The scale is the largest |value| of the same derivative order and coordinate over all
// evaluation points, so that a derivative crossing zero is not judged relative to ~0.
void expect_matches(const splinekit::bspline<double>& s, const table& t, double tol) {
  const auto& u = get(t, "eval");
  const auto dim = static_cast<std::size_t>(get(t, "ydim")[0]);
  for (int d = 0; d <= 2; ++d) {
    const auto& ref = get(t, "d" + std::to_string(d));
    std::vector<double> scale(dim, 1.0);
    for (std::size_t i = 0; i < ref.size(); ++i)
      scale[i % dim] = std::max(scale[i % dim], std::abs(ref[i]));
    std::vector<double> out(3 * dim);
    for (std::size_t i = 0; i < u.size(); ++i) {
      s.derivatives(u[i], 2, out);
      for (std::size_t c = 0; c < dim; ++c)
        EXPECT_NEAR(out[static_cast<std::size_t>(d) * dim + c], ref[i * dim + c], tol * scale[c])
            << "derivative " << d << " at u = " << u[i] << " coordinate " << c;
    }
  }
}

splinekit::interpolation_options<double> options_of(const table& t) {
  splinekit::interpolation_options<double> o;
  o.degree = static_cast<int>(get(t, "degree")[0]);
  for (const char* side : {"start", "end"}) {
    const auto r = t.equal_range(side);
    for (auto it = r.first; it != r.second; ++it) {
      splinekit::end_derivative<double> d{
          static_cast<int>(it->second[0]),
          std::vector<double>(it->second.begin() + 1, it->second.end())};
      (std::string(side) == "start" ? o.start : o.end).push_back(d);
    }
  }
  return o;
}

class interp_reference : public ::testing::TestWithParam<std::string> {};

// 1e-12 relative (to each derivative's scale) covers both solvers' rounding: the systems are
// well conditioned (collocation matrices of B-splines on data with spacing ratios below 8).
constexpr double interp_tol = 1e-12;

TEST_P(interp_reference, scipy_placement_matches_make_interp_spline) {
  const auto t = load("interp_" + GetParam());
  auto o = options_of(t);
  o.placement = splinekit::knot_placement::scipy;
  const auto& x = get(t, "x");
  const auto dim = static_cast<std::size_t>(get(t, "ydim")[0]);
  const auto s = splinekit::interpolate<double>(x, get(t, "y"), dim, o);
  // The knot vector must be SciPy's, bit for bit (same arithmetic: copies and midpoints).
  const auto& knots = get(t, "knots");
  ASSERT_EQ(s.knots().size(), knots.size());
  for (std::size_t i = 0; i < knots.size(); ++i) EXPECT_EQ(s.knots()[i], knots[i]) << "knot " << i;
  expect_matches(s, t, interp_tol);
}

TEST_P(interp_reference, given_knots_match_make_interp_spline) {
  const auto t = load("interp_" + GetParam());
  auto o = options_of(t);
  o.placement = splinekit::knot_placement::given;
  o.knots = get(t, "knots");
  const auto dim = static_cast<std::size_t>(get(t, "ydim")[0]);
  expect_matches(splinekit::interpolate<double>(get(t, "x"), get(t, "y"), dim, o), t, interp_tol);
}

INSTANTIATE_TEST_SUITE_P(scipy, interp_reference,
                         ::testing::Values("notaknot_k1", "notaknot_k3", "notaknot_k5",
                                           "midpoints_k2", "clamped_k3", "d1d2_k5", "d1_k2",
                                           "d2d1_k4", "natural_k3"));

class lsq_reference : public ::testing::TestWithParam<std::string> {};

TEST_P(lsq_reference, matches_make_lsq_spline) {
  const auto t = load("lsq_" + GetParam());
  const int p = static_cast<int>(get(t, "degree")[0]);
  const auto dim = static_cast<std::size_t>(get(t, "ydim")[0]);
  const auto& w = get(t, "weights");
  const auto s = splinekit::fit<double>(get(t, "x"), get(t, "y"), dim,
                                        splinekit::knot_vector<double>(get(t, "knots"), p), w);
  // Both sides solve the same normal equations by banded Cholesky; their condition number is
  // below ~1e4 here, so 1e-12 relative leaves room for the different summation orders.
  expect_matches(s, t, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(scipy, lsq_reference,
                         ::testing::Values("k3_unweighted", "k3_weighted", "k1_weighted",
                                           "k2_weighted", "k5_weighted"));

}  // namespace
