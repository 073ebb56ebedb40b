// SPDX-License-Identifier: MIT
// pchip and akima against SciPy's PchipInterpolator and Akima1DInterpolator (data:
// tests/reference/generate_cubic.py) on random, step (flat runs, sign changes) and monotone
// data, 2 to 31 points, one and two columns: values and first and second derivatives at
// random points and at every node.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <splinekit/monotone.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

using splinekit_test::files_with_prefix;
using splinekit_test::read_records;
using splinekit_test::records;

class monotone_reference : public ::testing::TestWithParam<std::string> {};

TEST_P(monotone_reference, matches_scipy) {
  auto r = read_records(GetParam());
  ASSERT_FALSE(r["x"].empty()) << GetParam();
  const auto cols = static_cast<std::size_t>(r["columns"].at(0));
  const bool is_pchip = GetParam().find("monotone_pchip_") != std::string::npos;
  const auto s = is_pchip ? splinekit::pchip<double>(r["x"], r["y"], cols)
                          : splinekit::akima<double>(r["x"], r["y"], cols);
  const auto& t = r["t"];
  std::vector<double> out(cols);
  for (int k = 0; k <= 2; ++k) {
    const auto& ref = r["d" + std::to_string(k)];
    ASSERT_EQ(ref.size(), t.size() * cols);
    // Norm-wise relative error: 1e-12 of the largest |reference| of this derivative and column
    // (pointwise relative error is meaningless where the reference crosses zero), but at least
    // of max|y| / (x range)^k, the scale of a k-th derivative of this data (a line's second
    // derivative is 0 in SciPy and 1e-15 here). Both compute the same local slope formulas and
    // differ by a few rounding errors.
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
            << GetParam() << " derivative " << k << " column " << c << " at t = " << t[i];
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(scipy, monotone_reference,
                         ::testing::ValuesIn(files_with_prefix("monotone_")),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           auto name = std::filesystem::path(p.param).stem().string();
                           return name;
                         });

TEST(monotone_reference, all_files_present) {
  // pchip: 3 shapes x 4 sizes x 2 column counts; akima: 3 shapes x 3 sizes x 2 column counts.
  EXPECT_EQ(files_with_prefix("monotone_").size(), 42u);
}

}  // namespace
