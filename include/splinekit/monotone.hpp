// SPDX-License-Identifier: MIT
#pragma once
// Shape-preserving C1 piecewise cubics for function data y(x), one or many columns: PCHIP
// (Fritsch–Carlson with Butland's harmonic mean, as SciPy's PchipInterpolator), Akima
// (as SciPy's Akima1DInterpolator) and modified Akima ("makima", as MATLAB). All return
// ppoly<Real> (order 4); only the node slopes differ.

#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/monotone.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <vector>

namespace splinekit {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

namespace detail {

template <scalar Real>
[[nodiscard]] int sign_of(const Real& v) {
  return v > Real(0) ? 1 : (v < Real(0) ? -1 : 0);
}

/// PCHIP's one-sided three-point end slope, shape-preserving (Moler, pchiptx.m; SciPy).
template <scalar Real>
[[nodiscard]] Real pchip_end_slope(const Real& h0, const Real& h1, const Real& m0, const Real& m1) {
  const Real two(2), three(3);
  Real d = ((two * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign_of(d) != sign_of(m0)) return Real(0);
  if (sign_of(m0) != sign_of(m1) && abs_value(d) > three * abs_value(m0)) return three * m0;
  return d;
}

/// Akima's and makima's node slopes; `modified` selects makima's weights.
template <scalar Real>
[[nodiscard]] std::vector<Real> akima_slopes(std::span<const Real> x, std::span<const Real> y,
                                             std::size_t cols, bool modified) {
  const std::size_t np = x.size(), n = np - 1;  // points, segments
  std::vector<Real> out(np * cols);
  // m[j + 2] = delta_j for the n segment slopes, two extrapolated slopes at each side.
  std::vector<Real> m(n + 4);
  const Real two(2), half = Real(1) / Real(2);
  for (std::size_t c = 0; c < cols; ++c) {
    for (std::size_t j = 0; j < n; ++j)
      m[j + 2] = (y[(j + 1) * cols + c] - y[j * cols + c]) / (x[j + 1] - x[j]);
    if (n == 1) {  // two points: a line
      out[c] = m[2];
      out[cols + c] = m[2];
      continue;
    }
    m[1] = two * m[2] - m[3];
    m[0] = two * m[1] - m[2];
    m[n + 2] = two * m[n + 1] - m[n];
    m[n + 3] = two * m[n + 2] - m[n + 1];
    // weights f1 (from the right pair of slopes) and f2 (left pair) at every node
    const auto f_right = [&](std::size_t i) {  // |d_{i+1} - d_i| (+ |d_{i+1} + d_i| / 2)
      Real f = abs_value(m[i + 3] - m[i + 2]);
      if (modified) f += half * abs_value(m[i + 3] + m[i + 2]);
      return f;
    };
    const auto f_left = [&](std::size_t i) {  // |d_{i-1} - d_{i-2}| (+ |d_{i-1} + d_{i-2}| / 2)
      Real f = abs_value(m[i + 1] - m[i]);
      if (modified) f += half * abs_value(m[i + 1] + m[i]);
      return f;
    };
    // SciPy treats weights below 1e-9 of the largest as zero (floating point only); here the
    // largest is taken per column, so that columns stay independent.
    Real big(0);
    for (std::size_t i = 0; i < np; ++i) {
      const Real f12 = f_right(i) + f_left(i);
      if (f12 > big) big = f12;
    }
    Real threshold(0);
    if constexpr (std::floating_point<Real>) threshold = Real(1e-9) * big;
    for (std::size_t i = 0; i < np; ++i) {
      const Real f1 = f_right(i), f2 = f_left(i), f12 = f1 + f2;
      out[i * cols + c] =
          f12 > threshold ? (f1 * m[i + 1] + f2 * m[i + 2]) / f12 : half * (m[i + 3] + m[i]);
    }
  }
  return out;
}

}  // namespace detail

/// PCHIP: the piecewise cubic Hermite interpolant with Fritsch–Carlson slopes (Butland's
/// weighted harmonic mean inside, Moler's shape-preserving three-point slopes at the ends),
/// exactly as SciPy's PchipInterpolator.
///
/// Guarantees: interpolates; C1; monotone on every interval where the data is monotone
/// (no overshoot); a local extremum of the data gets slope 0. Columns are independent.
/// With 2 points: the line. Complexity: O(n columns).
/// @param x  finite, strictly increasing, at least 2 values
/// @param y  point-major (y[i * columns + c]), finite, x.size() * columns values
/// @throws invalid_input  a rule above is broken (the message names the index)
///
///     const std::vector<double> x{0, 1, 2, 3}, y{0, 0, 1, 1};
///     auto s = splinekit::pchip<double>(x, y);  // never leaves [0, 1]
///
/// Reference: Fritsch & Carlson, SIAM J. Numer. Anal. 17 (1980) 238–246; Fritsch & Butland,
/// SIAM J. Sci. Stat. Comput. 5 (1984) 300–304; Moler, "Numerical Computing with MATLAB", 3.6.
template <scalar Real>
[[nodiscard]] ppoly<Real> pchip(std::span<const Real> x, std::span<const Real> y,
                                std::size_t columns = 1) {
  const std::size_t cols = columns;
  detail::require_function_data(x, y, cols, 2, "pchip");
  const std::size_t np = x.size(), n = np - 1;
  if constexpr (std::floating_point<Real>) {
    // One column: one streaming pass (detail/monotone.hpp), the same bits as the passes
    // below; they run when its flag is up (K8's checks decide there).
    if (cols == 1 && n >= 2) {
      const auto h = [&](std::size_t k) { return Real(x[k + 1] - x[k]); };
      const auto m = [&](std::size_t k) { return Real((y[k + 1] - y[k]) / h(k)); };
      const Real s0 = detail::pchip_end_slope(h(0), h(1), m(0), m(1));
      const Real sn = detail::pchip_end_slope(h(n - 1), h(n - 2), m(n - 1), m(n - 2));
      detail::uninit_vector<Real> xs, coef;
      if (detail::pchip_stream(x, y, s0, sn, xs, coef)) {
        ppoly<Real> p(detail::ppoly_trusted{}, std::move(xs), std::move(coef), 4, 1);
        detail::pin_last_key(p, y.subspan(n, 1));  // the last key exactly (detail/ppoly.hpp)
        return p;
      }
    }
  }
  detail::uninit_vector<Real> d(np * cols);  // every slope is assigned below
  detail::uninit_vector<Real> m(n);          // one column's chord slopes
  const Real two(2);
  // The chord slopes and interior slopes of column c; floating point: compiled for the CPU's
  // level (detail::isa_invoke, the same bits at every level).
  const auto interior = [&, xs = x.data(), ys = y.data(), ms = m.data(),
                         ds = d.data()](std::size_t c) {
    for (std::size_t k = 0; k < n; ++k)
      ms[k] = (ys[(k + 1) * cols + c] - ys[k * cols + c]) / (xs[k + 1] - xs[k]);
    // The interior slope is the weighted harmonic mean of its chords' slopes when they have
    // one strict sign, else 0. In floating point both are computed and one selected, so the
    // loop has no branch and vectorizes (a division by a zero slope gives an unused inf); an
    // exact Real divides only when the mean is taken.
    for (std::size_t i = 1; i < n; ++i) {
      const Real m0 = ms[i - 1], m1 = ms[i];
      const Real h0 = xs[i] - xs[i - 1], h1 = xs[i + 1] - xs[i];
      if constexpr (std::floating_point<Real>) {
        ds[i * cols + c] = detail::pchip_interior_slope(h0, h1, m0, m1);
      } else {
        const Real w1 = two * h1 + h0, w2 = h1 + two * h0;
        const bool same = (m0 > Real(0) && m1 > Real(0)) || (m0 < Real(0) && m1 < Real(0));
        ds[i * cols + c] = same ? Real((w1 + w2) / (w1 / m0 + w2 / m1)) : Real(0);
      }
    }
  };
  for (std::size_t c = 0; c < cols; ++c) {
    if (n == 1) {
      d[c] = d[cols + c] = (y[cols + c] - y[c]) / (x[1] - x[0]);
      m[0] = d[c];
      continue;
    }
    if constexpr (std::floating_point<Real>)
      detail::isa_invoke([&]() noexcept { interior(c); });
    else
      interior(c);
    const auto h = [&](std::size_t k) { return x[k + 1] - x[k]; };
    d[c] = detail::pchip_end_slope(h(0), h(1), m[0], m[1]);
    d[n * cols + c] = detail::pchip_end_slope(h(n - 1), h(n - 2), m[n - 1], m[n - 2]);
  }
  // one column: m holds every chord slope, which hermite_ppoly then need not divide again
  return detail::hermite_ppoly(x, y, std::span<const Real>(d), cols, "pchip",
                               cols == 1 ? std::span<const Real>(m) : std::span<const Real>());
}
template <scalar Real>
[[nodiscard]] ppoly<Real> pchip(const std::vector<Real>& x, const std::vector<Real>& y,
                                std::size_t columns = 1) {
  return pchip(std::span<const Real>(x), std::span<const Real>(y), columns);
}

/// Akima's interpolant: slopes t_i = (|d_{i+1} - d_i| d_{i-1} + |d_{i-1} - d_{i-2}| d_i) /
/// (|d_{i+1} - d_i| + |d_{i-1} - d_{i-2}|) of the segment slopes d, two slopes extrapolated
/// linearly at each end, and the mean (d_{i-1} + d_i) / 2 where both weights vanish — as
/// SciPy's Akima1DInterpolator (1.10).
///
/// Guarantees: interpolates; C1; local (a node moves the curve on at most 3 segments each
/// side); reproduces linear data; little overshoot, but not monotone in general.
/// Difference from SciPy: weights below 1e-9 of the largest are zeroed per column (SciPy takes
/// the largest over all columns); exact Real zeroes only exact zeros. 2 points: the line.
/// Complexity: O(n columns).
/// @param x, y  as for pchip (at least 2 points)
/// @throws invalid_input  see pchip
///
///     auto s = splinekit::akima<double>(std::vector<double>{0, 1, 2, 3, 4},
///                                       std::vector<double>{0, 1, 1, 0, 2});
///
/// Reference: H. Akima, J. ACM 17 (1970) 589–602.
template <scalar Real>
[[nodiscard]] ppoly<Real> akima(std::span<const Real> x, std::span<const Real> y,
                                std::size_t columns = 1) {
  detail::require_function_data(x, y, columns, 2, "akima");
  const auto t = detail::akima_slopes(x, y, columns, false);
  return detail::hermite_ppoly(x, y, std::span<const Real>(t), columns, "akima");
}
template <scalar Real>
[[nodiscard]] ppoly<Real> akima(const std::vector<Real>& x, const std::vector<Real>& y,
                                std::size_t columns = 1) {
  return akima(std::span<const Real>(x), std::span<const Real>(y), columns);
}

/// Modified Akima ("makima"): Akima with weights w1 = |d_{i+1} - d_i| + |d_{i+1} + d_i| / 2 and
/// w2 = |d_{i-1} - d_{i-2}| + |d_{i-1} + d_{i-2}| / 2, as MATLAB's makima and SciPy >= 1.13's
/// Akima1DInterpolator(method="makima").
///
/// Guarantees: as akima, and also: a flat run of data (d_{i-1} = d_i = 0) gets slope 0, so
/// step data does not overshoot; equals akima wherever the added terms vanish on both sides.
/// Complexity: O(n columns).
/// @throws invalid_input  see pchip
///
/// Reference: C. Moler, "Makima Piecewise Cubic Interpolation", MathWorks blog, 2019.
template <scalar Real>
[[nodiscard]] ppoly<Real> makima(std::span<const Real> x, std::span<const Real> y,
                                 std::size_t columns = 1) {
  detail::require_function_data(x, y, columns, 2, "makima");
  const auto t = detail::akima_slopes(x, y, columns, true);
  return detail::hermite_ppoly(x, y, std::span<const Real>(t), columns, "makima");
}
template <scalar Real>
[[nodiscard]] ppoly<Real> makima(const std::vector<Real>& x, const std::vector<Real>& y,
                                 std::size_t columns = 1) {
  return makima(std::span<const Real>(x), std::span<const Real>(y), columns);
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit
