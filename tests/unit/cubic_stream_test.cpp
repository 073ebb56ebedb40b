// SPDX-License-Identifier: MIT
// The streaming cubic_spline construction (cubic_spline.hpp) against the plain assembly it
// replaced: three diagonals, solve_tridiagonal, then the Hermite coefficients. Both perform
// the same operations in the same order, so the results must agree bit for bit, for every
// end condition, point count and column count (the compile-time 1..3 and the generic path).
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/detail/tridiagonal.hpp>
#include <splinekit/error.hpp>
#include <string>
#include <vector>

#include "cubic_test_data.hpp"

namespace {

using splinekit::cubic_end;
using splinekit::cubic_end_kind;

// The reference: the construction as written before the streaming rewrite.
std::vector<double> plain_coefficients(const std::vector<double>& x, const std::vector<double>& y,
                                       std::size_t cols, cubic_end<double> lo,
                                       cubic_end<double> hi) {
  using kind = cubic_end_kind;
  const std::size_t n = x.size() - 1;
  std::vector<double> dx(n), slope(n * cols), s((n + 1) * cols);
  for (std::size_t k = 0; k < n; ++k) {
    dx[k] = x[k + 1] - x[k];
    for (std::size_t c = 0; c < cols; ++c)
      slope[k * cols + c] = (y[(k + 1) * cols + c] - y[k * cols + c]) / dx[k];
  }
  auto ev = [](const cubic_end<double>& e, std::size_t c) {
    return e.value.empty() ? 0.0 : e.value[c];
  };
  if (n == 1) {
    if (lo.kind == kind::not_a_knot) lo = cubic_end<double>::first_derivative(slope);
    if (hi.kind == kind::not_a_knot) hi = cubic_end<double>::first_derivative(slope);
  }
  std::vector<double> lower(n + 1, 0.0), diag(n + 1), upper(n + 1, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    lower[i] = dx[i];
    diag[i] = 2.0 * (dx[i - 1] + dx[i]);
    upper[i] = dx[i - 1];
    for (std::size_t c = 0; c < cols; ++c)
      s[i * cols + c] = 3.0 * (dx[i] * slope[(i - 1) * cols + c] + dx[i - 1] * slope[i * cols + c]);
  }
  if (n == 2 && lo.kind == kind::not_a_knot && hi.kind == kind::not_a_knot) {
    diag[0] = upper[0] = lower[2] = diag[2] = 1.0;
    for (std::size_t c = 0; c < cols; ++c) {
      s[c] = 2.0 * slope[c];
      s[2 * cols + c] = 2.0 * slope[cols + c];
    }
  } else {
    if (lo.kind == kind::first_derivative) {
      diag[0] = 1.0;
      for (std::size_t c = 0; c < cols; ++c) s[c] = ev(lo, c);
    } else if (lo.kind == kind::not_a_knot) {
      const double d = x[2] - x[0];
      diag[0] = dx[1];
      upper[0] = d;
      for (std::size_t c = 0; c < cols; ++c)
        s[c] = ((dx[0] + 2.0 * d) * dx[1] * slope[c] + dx[0] * dx[0] * slope[cols + c]) / d;
    } else {
      diag[0] = 2.0;
      upper[0] = 1.0;
      for (std::size_t c = 0; c < cols; ++c) s[c] = 3.0 * slope[c] - 0.5 * ev(lo, c) * dx[0];
    }
    if (hi.kind == kind::first_derivative) {
      diag[n] = 1.0;
      for (std::size_t c = 0; c < cols; ++c) s[n * cols + c] = ev(hi, c);
    } else if (hi.kind == kind::not_a_knot) {
      const double d = x[n] - x[n - 2];
      diag[n] = dx[n - 2];
      lower[n] = d;
      for (std::size_t c = 0; c < cols; ++c)
        s[n * cols + c] = (dx[n - 1] * dx[n - 1] * slope[(n - 2) * cols + c] +
                           (2.0 * d + dx[n - 1]) * dx[n - 2] * slope[(n - 1) * cols + c]) /
                          d;
    } else {
      diag[n] = 2.0;
      lower[n] = 1.0;
      for (std::size_t c = 0; c < cols; ++c)
        s[n * cols + c] = 3.0 * slope[(n - 1) * cols + c] + 0.5 * ev(hi, c) * dx[n - 1];
    }
  }
  splinekit::detail::solve_tridiagonal(lower, diag, upper, std::span<double>(s), cols);
  std::vector<double> coef(n * 4 * cols);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < cols; ++c) {
      const double h = x[k + 1] - x[k];
      const double sl = (y[(k + 1) * cols + c] - y[k * cols + c]) / h;
      const double s0 = s[k * cols + c], s1 = s[(k + 1) * cols + c];
      const double rh = 1.0 / h;  // the Hermite step's one division (cubic_hermite.hpp)
      const double t = (s0 + s1 - sl - sl) * rh;
      double* a = coef.data() + k * 4 * cols + c;
      a[0] = y[k * cols + c];
      a[cols] = s0;
      a[2 * cols] = (sl - s0) * rh - t;
      a[3 * cols] = t * rh;
    }
  return coef;
}

using cubic_test::ends;
using cubic_test::make_data;

TEST(CubicStream, BitIdenticalToPlainAssemblyForEveryEndConditionAndShape) {
  for (std::size_t cols : {1U, 2U, 3U, 4U, 7U, 20U})
    for (std::size_t points : {2U, 3U, 4U, 5U, 17U, 200U}) {
      const auto d = make_data(points, cols, 1000 * cols + points);
      for (const auto& lo : ends(cols))
        for (const auto& hi : ends(cols)) {
          const auto p = splinekit::cubic_spline(d.x, d.y, cols, lo, hi);
          const auto want = plain_coefficients(d.x, d.y, cols, lo, hi);
          const auto got = p.coefficients();
          ASSERT_EQ(got.size(), want.size());
          for (std::size_t i = 0; i < want.size(); ++i)
            ASSERT_EQ(got[i], want[i])
                << "cols " << cols << " points " << points << " ends " << static_cast<int>(lo.kind)
                << "/" << static_cast<int>(hi.kind) << " index " << i;
          ASSERT_EQ(std::vector<double>(p.breakpoints().begin(), p.breakpoints().end()), d.x);
        }
    }
}

TEST(CubicStream, CurveWithMovedParametersMatchesExplicitParameters) {
  // cubic_spline_curve moves its parameter vector into the result: same breakpoints and
  // coefficients as passing the same parameters explicitly.
  const auto d = make_data(50, 3, 7);
  const auto c =
      splinekit::cubic_spline_curve(d.y, 3, splinekit::parameterization::uniform,
                                    cubic_end<double>::natural(), cubic_end<double>::natural());
  std::vector<double> t(50);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / 49.0;  // [0, 1]
  const auto s = splinekit::cubic_spline(t, d.y, 3, cubic_end<double>::natural(),
                                         cubic_end<double>::natural());
  EXPECT_EQ(std::vector<double>(c.breakpoints().begin(), c.breakpoints().end()), t);
  EXPECT_EQ(std::vector<double>(c.coefficients().begin(), c.coefficients().end()),
            std::vector<double>(s.coefficients().begin(), s.coefficients().end()));
}

TEST(CubicStream, NegligiblePivotStillThrowsNumericalError) {
  // Valid spline data never reaches a small pivot, so check the row helper the streaming
  // solver and tridiagonal_factor share: a zero pivot on row 2 of 3 throws and names the row.
  double ratio = 0;
  EXPECT_THROW((void)splinekit::detail::thomas_row<double>(2, 3, 1.0, 1.0, 0.0, 1.0, ratio),
               splinekit::numerical_error);
  try {
    (void)splinekit::detail::thomas_row<double>(2, 3, 1.0, 1.0, 0.0, 1.0, ratio);
  } catch (const splinekit::numerical_error& e) {
    EXPECT_NE(std::string(e.what()).find("pivot 2 = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
