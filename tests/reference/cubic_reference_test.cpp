// SPDX-License-Identifier: MIT
// cubic_spline against SciPy's CubicSpline (data: tests/reference/generate_cubic.py) for every
// end condition, 2 to 23 points, one and three columns: values and first and second
// derivatives at random points and at every node. uniform_cubic_spline against the same on
// equally spaced abscissas (uniform_* files), from the abscissas and from (x0, h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

using splinekit_test::files_with_prefix;
using splinekit_test::read_records;
using splinekit_test::records;

splinekit::cubic_end<double> end_from(const std::vector<double>& rec) {
  std::vector<double> v(rec.begin() + 1, rec.end());
  switch (static_cast<int>(rec.at(0))) {
    case 0:
      return splinekit::cubic_end<double>::not_a_knot();
    case 1:
      return splinekit::cubic_end<double>::natural();
    case 2:
      return splinekit::cubic_end<double>::first_derivative(v);
    case 3:
      return splinekit::cubic_end<double>::second_derivative(v);
    default:
      return splinekit::cubic_end<double>::periodic();
  }
}

class cubic_reference : public ::testing::TestWithParam<std::string> {};

// Compares eval(t, out, k) of spline `s` with the file's d0..d2 records. Norm-wise relative
// error: 1e-12 of the largest |reference| of this derivative and column (pointwise relative
// error is meaningless where the reference crosses zero), but at least of max|y| / (x
// range)^k, the scale of a k-th derivative of this data (a line's second derivative is 0 in
// SciPy and 1e-15 here). Both sides solve the same well-conditioned (diagonally dominant)
// system and differ by a few rounding errors.
template <class Spline>
void expect_matches_records(records& r, const Spline& s, std::size_t cols,
                            const std::string& what) {
  const auto& t = r["t"];
  std::vector<double> out(cols);
  for (int k = 0; k <= 2; ++k) {
    const auto& ref = r["d" + std::to_string(k)];
    ASSERT_EQ(ref.size(), t.size() * cols);
    const auto& x = r["x"];
    const double range = x.back() - x.front();
    for (std::size_t c = 0; c < cols; ++c) {
      double big = 0, ybig = 0;
      for (std::size_t i = 0; i < t.size(); ++i) big = std::max(big, std::fabs(ref[i * cols + c]));
      for (std::size_t i = 0; i < x.size(); ++i)
        ybig = std::max(ybig, std::fabs(r["y"][i * cols + c]));
      const double tol = 1e-12 * std::max(big, ybig / std::pow(range, k));
      for (std::size_t i = 0; i < t.size(); ++i) {
        s.eval(t[i], out, k);
        EXPECT_NEAR(out[c], ref[i * cols + c], tol)
            << what << " derivative " << k << " column " << c << " at t = " << t[i];
      }
    }
  }
}

TEST_P(cubic_reference, matches_scipy_cubic_spline) {
  auto r = read_records(GetParam());
  ASSERT_FALSE(r["x"].empty()) << GetParam();
  const auto cols = static_cast<std::size_t>(r["columns"].at(0));
  const auto s = splinekit::cubic_spline<double>(r["x"], r["y"], cols, end_from(r["left"]),
                                                 end_from(r["right"]));
  expect_matches_records(r, s, cols, GetParam());
}

INSTANTIATE_TEST_SUITE_P(scipy, cubic_reference, ::testing::ValuesIn(files_with_prefix("cubic_")),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           auto name = std::filesystem::path(p.param).stem().string();
                           return name;
                         });

class uniform_reference : public ::testing::TestWithParam<std::string> {};

TEST_P(uniform_reference, matches_scipy_cubic_spline_on_equally_spaced_x) {
  auto r = read_records(GetParam());
  ASSERT_FALSE(r["x"].empty()) << GetParam();
  const auto cols = static_cast<std::size_t>(r["columns"].at(0));
  const auto left = end_from(r["left"]), right = end_from(r["right"]);
  const splinekit::uniform_cubic_spline<double> from_x(r["x"], r["y"], cols, left, right);
  expect_matches_records(r, from_x, cols, GetParam() + " (from x)");
  const splinekit::uniform_cubic_spline<double> from_grid(r["grid"].at(0), r["grid"].at(1), r["y"],
                                                          cols, left, right);
  expect_matches_records(r, from_grid, cols, GetParam() + " (from x0, h)");
}

INSTANTIATE_TEST_SUITE_P(scipy, uniform_reference,
                         ::testing::ValuesIn(files_with_prefix("uniform_")),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return std::filesystem::path(p.param).stem().string();
                         });

TEST(cubic_reference, all_files_present) {
  // uniform: 6 end conditions x 6 sizes x 2 column counts, minus mixed_nak and periodic at 2
  EXPECT_EQ(files_with_prefix("uniform_").size(), 68u);
  // 8 end conditions x 4 sizes x 2 column counts, minus mixed_nak with 2 points.
  EXPECT_EQ(files_with_prefix("cubic_").size(), 62u);
}

}  // namespace
