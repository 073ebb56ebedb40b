// SPDX-License-Identifier: MIT
// The C++ side of tests/reference/measure_gcv_agreement.py (compiled by it): reads n, x[n],
// y[n] and SciPy's GCV lambda from stdin; prints our GCV lambda, our GCV value there, our GCV
// value at SciPy's lambda, and max_i |s_ours(x_i) - s_at_scipys_lambda(x_i)| / max|y| (the
// spline difference the two lambdas make).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <splinekit/smoothing.hpp>
#include <vector>

int main() {
  std::size_t n = 0;
  std::cin >> n;
  std::vector<double> x(n), y(n);
  for (auto& v : x) std::cin >> v;
  for (auto& v : y) std::cin >> v;
  double lam_scipy = 0;
  std::cin >> lam_scipy;
  const auto ours = splinekit::smoothing_spline_gcv(x, y, 1);
  const auto at = splinekit::smoothing_spline(x, y, 1, lam_scipy);
  double d = 0, ymax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    d = std::max(d, std::fabs(ours.spline.value(x[i], 0) - at.spline.value(x[i], 0)));
    ymax = std::max(ymax, std::fabs(y[i]));
  }
  std::printf("%.17g %.17g %.17g %.17g %d\n", ours.lambda, ours.gcv, at.gcv, d / ymax,
              ours.evaluations);
}
