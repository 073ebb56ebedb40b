// SPDX-License-Identifier: MIT
// Cubic smoothing splines against SciPy 1.10's make_smoothing_spline, with lambda given and
// with lambda chosen by SciPy's GCV; data from tests/reference/generate_smoothing.py (random
// sets with fixed seeds, 5..400 points, weights, x near 1e6, x scaled by 1e-3 and 1e3, y
// scaled by 1e-8 and 1e8).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <span>
#include <splinekit/smoothing.hpp>
#include <string>
#include <vector>

#include "reference_data.hpp"

namespace {

using table = std::map<std::string, std::vector<double>>;

table load(const std::string& file) {
  table t;
  for (auto& [tag, v] : splinekit_test::read_reference(file)) t.emplace(tag, std::move(v));
  return t;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double e : v) m = std::max(m, std::abs(e));
  return m;
}

// The agreement the issue asks for: 1e-10 relative to max |y| for the values. s' and s''
// amplify the rounding of the coefficients by ~1/h and ~1/h^2 against the values (h ~ 10/n
// here), so they are held to 1e-9 and 1e-8 of their own scale (max |s^(d)| over the points).
// Where SciPy's own double-precision solve is off the exact spline by more (scipy_error: its
// basis makes X + lam W^-1 E ill-conditioned for large lam on many points or on x scaled by
// 1e-3; measured up to 3e-3), the value bound grows by SciPy's error (x4 between the nodes,
// where it was not measured) and the derivatives are compared only where SciPy is accurate
// (scipy_error below 1e-11); expect_exact checks ours everywhere.
constexpr double tol[3] = {1e-10, 1e-9, 1e-8};

void expect_spline_matches(const splinekit::bspline<double>& s, const table& t,
                           const std::string& what) {
  const auto& u = t.at("eval");
  const double yscale = max_abs(t.at("y"));
  const double scipy_error = t.at("scipy_error")[0];
  std::vector<double> out(3);
  for (int d = 0; d <= (scipy_error < 1e-11 ? 2 : 0); ++d) {
    const auto& ref = t.at("d" + std::to_string(d));
    const double scale = d == 0 ? std::max(yscale, max_abs(ref)) : max_abs(ref);
    const double bound = tol[d] * scale + (d == 0 ? 4 * scipy_error * yscale : 0.0);
    for (std::size_t i = 0; i < u.size(); ++i) {
      s.derivatives(u[i], 2, out);
      ASSERT_NEAR(out[static_cast<std::size_t>(d)], ref[i], bound)
          << what << ": derivative " << d << " at u = " << u[i];
    }
  }
  // SciPy's knot vector, bit for bit (copies of x), and its coefficients as the values.
  const auto& knots = t.at("knots");
  ASSERT_EQ(s.knots().size(), knots.size()) << what;
  for (std::size_t i = 0; i < knots.size(); ++i) EXPECT_EQ(s.knots()[i], knots[i]) << what;
  const auto& c = t.at("coefficients");
  ASSERT_EQ(s.control_points().size(), c.size()) << what;
  const double cscale = std::max(yscale, max_abs(c));
  for (std::size_t i = 0; i < c.size(); ++i)
    EXPECT_NEAR(s.control_points()[i], c[i], tol[0] * cscale + 4 * scipy_error * yscale)
        << what << ": coefficient " << i;
}

// Against the 40-digit values of the same spline at the nodes: s(x_i) to 1e-10 of max |y|,
// or to SciPy's own error where that is larger (never worse than SciPy; measured: ours is
// 2-20x closer than SciPy's in those cases, 8e-8 vs 5e-9 at n = 300, lam = 1e5), and s''(x_i)
// to 1e-8 of max |s''| plus what the value bound e allows a cubic between nodes h apart,
// 8 e / h_min^2 (nearly straight splines of huge lam have tiny s'').
void expect_exact(const splinekit::bspline<double>& s, const table& t, const std::string& what) {
  const auto& x = t.at("x");
  const auto& g = t.at("exact_g");
  const auto& gamma = t.at("exact_gamma");
  const double yscale = max_abs(t.at("y")), gscale = max_abs(gamma);
  const double e = std::max(1e-10, t.at("scipy_error")[0]) * yscale;
  double hmin = x[1] - x[0];
  for (std::size_t i = 1; i < x.size(); ++i) hmin = std::min(hmin, x[i] - x[i - 1]);
  std::vector<double> out(3);
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.derivatives(x[i], 2, out);
    ASSERT_NEAR(out[0], g[i], e) << what << ": s(x[" << i << "])";
    ASSERT_NEAR(out[2], gamma[i], 1e-8 * gscale + 8 * e / (hmin * hmin))
        << what << ": s''(x[" << i << "])";
  }
}

class smoothing_reference : public ::testing::TestWithParam<std::string> {};

TEST_P(smoothing_reference, same_lambda_gives_scipys_spline) {
  const auto t = load(GetParam());
  const auto& x = t.at("x");
  const std::vector<double> w = t.count("w") ? t.at("w") : std::vector<double>{};
  const double lam = t.at("lam")[0];
  const auto r = splinekit::smoothing_spline<double>(x, t.at("y"), 1, lam, w);
  EXPECT_EQ(r.lambda, lam);
  expect_spline_matches(r.spline, t, "lambda = SciPy's");
  expect_exact(r.spline, t, "lambda = SciPy's");
}

class smoothing_gcv_reference : public ::testing::TestWithParam<std::string> {};

TEST_P(smoothing_gcv_reference, gcv_chooses_scipys_lambda) {
  const auto t = load(GetParam());
  ASSERT_EQ(t.at("mode")[0], 1) << "a file named *gcv* holds a lambda chosen by GCV";
  const auto& x = t.at("x");
  const std::vector<double> w = t.count("w") ? t.at("w") : std::vector<double>{};
  const auto r = splinekit::smoothing_spline_gcv<double>(x, t.at("y"), 1, w);
  const double lam = t.at("lam")[0];
  // Ours at SciPy's lambda: the exact criterion there (SciPy's GCV value carries its rounding).
  const auto at_scipy = splinekit::smoothing_spline<double>(x, t.at("y"), 1, lam, w);
  // The search replays SciPy's bounded Brent step by step (same constants, same branches),
  // but a parabolic step's vertex moves with the last digits of the GCV values, which differ
  // from SciPy's by its solve's rounding (up to 1e-10 relative at n = 400): the paths agree
  // while those digits do (up to n ~ 200 here: same evaluations, lambda to ~1e-7 relative)
  // and end elsewhere inside the flat minimum beyond. So: lambda within 1e-4 relative plus
  // 10 xatol of SciPy's where SciPy's GCV is accurate (scipy_error < 1e-9), and everywhere
  // a GCV no worse than at SciPy's lambda, to 1e-8 relative (the values at two points inside
  // the final bracket differ by ~f'' xatol^2, below that).
  if (t.at("scipy_error")[0] < 1e-9) {
    EXPECT_NEAR(r.lambda, lam, 1e-4 * lam + 1e-4);
    EXPECT_NEAR(r.gcv, t.at("gcv")[0], 1e-8 * t.at("gcv")[0]);
  }
  EXPECT_LE(r.gcv, at_scipy.gcv * (1 + 1e-8));
  // Where the search made SciPy's choice (to 1e-9), the spline is SciPy's to 1e-10.
  if (std::abs(r.lambda - lam) <= 1e-9 * lam) expect_spline_matches(r.spline, t, "by GCV");
  expect_exact(at_scipy.spline, t, "lambda = SciPy's");
}

std::string case_name(const ::testing::TestParamInfo<std::string>& p) {
  auto name = std::filesystem::path(p.param).stem().string();
  for (char& c : name)  // 1e-08 and 1e+08 stay apart
    if (!std::isalnum(static_cast<unsigned char>(c))) c = c == '+' ? 'p' : c == '-' ? 'm' : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(scipy, smoothing_reference,
                         ::testing::ValuesIn(splinekit_test::files_with_prefix("smoothing_")),
                         case_name);

std::vector<std::string> gcv_files() {
  std::vector<std::string> out;
  for (auto& f : splinekit_test::files_with_prefix("smoothing_"))
    if (std::filesystem::path(f).stem().string().find("gcv") != std::string::npos) out.push_back(f);
  return out;
}

INSTANTIATE_TEST_SUITE_P(scipy, smoothing_gcv_reference, ::testing::ValuesIn(gcv_files()),
                         case_name);

}  // namespace
