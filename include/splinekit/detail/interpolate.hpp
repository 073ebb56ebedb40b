// SPDX-License-Identifier: MIT
#pragma once
// B-spline interpolation of any degree in floating point without pivoting: the collocation
// matrix of B-splines at sites that satisfy the Schoenberg-Whitney condition is totally
// positive, and Gaussian elimination without pivoting is stable for such matrices
// (de Boor & Pinkus, Linear Algebra Appl. 17 (1977) 11-23; de Boor, "A Practical Guide to
// Splines", ch. XIII: BANFAC). Rows are generated and eliminated in one sweep, so the band
// stays in the cache; the data rows' basis functions come from a Cox-de Boor triangle that
// multiplies by reciprocals of knot differences computed a block at a time (a vectorized
// loop of divisions instead of p (p + 1) / 2 scalar divisions per row). A pivot that is tiny
// relative to its row, or a large entry of U, hands the system back to the pivoting solver
// (detail/banded.hpp), so nothing degenerate gets worse. Not API.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// Where interpolate_unpivoted() gives up and the pivoting solver takes the system: a pivot
/// below 2^-26 of its row's largest entry (half the digits of double lost to cancellation),
/// or an entry of the normalized U above 2^26 (growth). Totally positive systems of data
/// sites that are not close to violating Schoenberg-Whitney stay far from both.
template <std::floating_point Real>
inline constexpr Real unpivoted_pivot_floor = Real(0x1p-26);
template <std::floating_point Real>
inline constexpr Real unpivoted_growth_cap = Real(0x1p26);

/// Solves the collocation system of interpolate_checked() (rows: the value at x_0, the
/// `start` derivatives at x_0, the values at x_1..x_{n-2}, the `end` derivatives at x_{n-1},
/// the value at x_{n-1}; unknowns the m = n + |start| + |end| control points, dim values
/// each) by elimination without pivoting, for degree P (knots.degree() == P). Writes cp
/// (m * dim) and returns true; returns false, cp unspecified, when a row's span leaves the
/// diagonal outside the row's support (the system is singular or needs pivoting), or a
/// pivot or U entry crosses the limits above. D: dim at compile time, 0 for any (dim).
/// Ends: a container of end_derivative<Real> (order, value).
/// Operations in a fixed order, no contraction: the same bits at every ISA level.
template <std::floating_point Real, std::size_t P, std::size_t D, class Ends>
[[nodiscard]] bool interpolate_unpivoted(const knot_vector<Real>& knots, std::span<const Real> x,
                                         std::span<const Real> y, std::size_t dim,
                                         const Ends& start, const Ends& end,
                                         std::vector<Real>& cp) {
  constexpr std::size_t W = P + 1;  // entries of a row
  if constexpr (D != 0) dim = D;
  const std::size_t n = x.size(), ns = start.size(), ne = end.size(), m = n + ns + ne;
  if (n < 2 || static_cast<std::size_t>(knots.degree()) != P || knots.count() != m) return false;
  const std::span<const Real> t = knots.values();
  const std::size_t last_span = knots.find_span(t.back());
  // The derivative rows (few): their basis derivatives before the sweep, row by row, the
  // start's by increasing order and the end's by decreasing order (a row permutation that
  // keeps the diagonal inside every row: at the end the order-k row is nonzero in the last
  // k + 1 columns only).
  const std::size_t nd = ns + ne;
  std::vector<Real> drow(nd * W);
  std::vector<std::size_t> dspan(nd);
  std::vector<const Real*> dvalue(nd);
  {
    std::vector<std::size_t> order(nd);
    for (std::size_t r = 0; r < nd; ++r) order[r] = r < ns ? r : r - ns;
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(ns),
              [&](std::size_t a, std::size_t b) { return start[a].order < start[b].order; });
    std::sort(order.begin() + static_cast<std::ptrdiff_t>(ns), order.end(),
              [&](std::size_t a, std::size_t b) { return end[a].order > end[b].order; });
    std::array<Real, (P + 1) * (P + 1)> ders{};
    for (std::size_t r = 0; r < nd; ++r) {
      const bool at_start = r < ns;
      const auto& e = at_start ? start[order[r]] : end[order[r]];
      const Real u = at_start ? x.front() : x.back();
      const std::size_t s = knots.find_span(u);
      const auto k = static_cast<std::size_t>(e.order);
      basis_derivatives(knots, s, u, e.order, std::span<Real>(ders.data(), W * (k + 1)));
      for (std::size_t j = 0; j < W; ++j) drow[r * W + j] = ders[k * W + j];
      dspan[r] = s;
      dvalue[r] = e.value.data();
    }
  }
  // U (normalized: unit diagonal not stored) P entries a row; right-hand sides, then X.
  uninit_vector<Real> u_rows(m * P);
  cp.resize((m + P) * dim);  // P rows of zeros after the last: the back substitution's pad
  Real* const up = u_rows.data();
  Real* const bp = cp.data();
  const Real* const ts = t.data();
  const Real* const xs = x.data();
  const Real* const ys = y.data();
  const Real* const dr = drow.data();
  // The row's abscissa index, or (for a derivative row) n + its index among drow.
  const auto row_source = [&](std::size_t i) -> std::size_t {
    if (i == 0) return 0;
    if (i <= ns) return n + (i - 1);
    if (i + 1 + ne < m) return i - ns;
    if (i + 1 < m) return n + ns + (i - (m - 1 - ne));
    return n - 1;
  };
  const auto sweep = [&, up, bp, ts, xs, ys, dr]() -> bool {
    constexpr std::size_t block = 256;  // rows per block of reciprocals (L1-resident)
    // rec[(j - 1) * stride + (a - a0)] = 1 / (t[a] - t[a - j]), a in [a0, a0 + stride)
    constexpr std::size_t stride = block + 2 * P + 2;
    std::array<Real, P * stride> rec;
    std::size_t span = knots.find_span(xs[0]);
    for (std::size_t i0 = 0; i0 < m; i0 += block) {
      const std::size_t i1 = std::min(m, i0 + block);
      // Data rows of this block span [span, span_end]; their triangle reads t[a] - t[a - j]
      // for a in [span + 1, span_end + P].
      std::size_t span_end = span;
      {
        const std::size_t src = row_source(i1 - 1);
        const Real ul = src < n ? xs[src] : xs[n - 1];
        while (span_end < last_span && !(ul < ts[span_end + 1])) ++span_end;
      }
      const std::size_t a0 = span + 1, count = span_end + P + 1 - a0;
      if (count > stride) return false;  // spans jump further than rows (given knots)
      for (std::size_t j = 1; j <= P; ++j) {
        Real* const rj = rec.data() + (j - 1) * stride;
        const Real* const hi = ts + a0;
        const Real* const lo = ts + a0 - j;
        for (std::size_t a = 0; a < count; ++a) rj[a] = Real(1) / (hi[a] - lo[a]);
      }
      for (std::size_t i = i0; i < i1; ++i) {
        const std::size_t src = row_source(i);
        std::array<Real, 2 * P + 1> w{};  // the row by column - first
        std::size_t s;
        Real* const bi = bp + i * dim;
        if (src < n) {  // a data row: its P + 1 basis values
          const Real u = xs[src];
          while (span < last_span && !(u < ts[span + 1])) ++span;
          s = span;
          std::array<Real, P + 1> left, right;
          for (std::size_t j = 1; j <= P; ++j) {
            left[j] = u - ts[s + 1 - j];
            right[j] = ts[s + j] - u;
          }
          w[0] = Real(1);
          for (std::size_t j = 1; j <= P; ++j) {
            const Real* const rj = rec.data() + (j - 1) * stride + (s + 1 - a0);
            Real saved(0);
            for (std::size_t r = 0; r < j; ++r) {
              const Real temp = w[r] * rj[r];
              w[r] = saved + right[r + 1] * temp;
              saved = left[j - r] * temp;
            }
            w[j] = saved;
          }
          if constexpr (D != 0) {
            for (std::size_t c = 0; c < D; ++c) bi[c] = ys[src * D + c];
          } else {
            for (std::size_t c = 0; c < dim; ++c) bi[c] = ys[src * dim + c];
          }
        } else {
          const std::size_t r = src - n;
          s = dspan[r];
          for (std::size_t j = 0; j < W; ++j) w[j] = dr[r * W + j];
          for (std::size_t c = 0; c < dim; ++c) bi[c] = dvalue[r][c];
        }
        const std::size_t first = s - P;
        if (first > i || first + P < i) return false;  // the diagonal outside the row
        Real scale(0);
        for (std::size_t j = 0; j < W; ++j) scale = std::max(scale, std::abs(w[j]));
        // eliminate columns first..i-1 with the rows above (their U rows, normalized)
        for (std::size_t d = 0; d < i - first; ++d) {
          const Real f = w[d];
          const Real* const uk = up + (first + d) * P;
          for (std::size_t j = 0; j < P; ++j) w[d + 1 + j] -= f * uk[j];
          const Real* const bk = bp + (first + d) * dim;
          if constexpr (D != 0) {
            for (std::size_t c = 0; c < D; ++c) bi[c] -= f * bk[c];
          } else {
            for (std::size_t c = 0; c < dim; ++c) bi[c] -= f * bk[c];
          }
        }
        const std::size_t di = i - first;
        const Real piv = w[di];
        if (!(std::abs(piv) >= unpivoted_pivot_floor<Real> * scale)) return false;
        const Real inv = Real(1) / piv;
        Real* const ui = up + i * P;
        Real big(0);
        for (std::size_t j = 0; j < P; ++j) {
          ui[j] = w[di + 1 + j] * inv;
          big = std::max(big, std::abs(ui[j]));
        }
        if (!(big <= unpivoted_growth_cap<Real>)) return false;
        if constexpr (D != 0) {
          for (std::size_t c = 0; c < D; ++c) bi[c] *= inv;
        } else {
          for (std::size_t c = 0; c < dim; ++c) bi[c] *= inv;
        }
      }
    }
    for (std::size_t c = 0; c < P * dim; ++c) bp[m * dim + c] = Real(0);
    // X = U^-1 B; U[i][j] is 0 past the last column. The farthest terms first: the chain
    // from one row to the next is then one product and one subtraction.
    for (std::size_t i = m; i-- > 0;) {
      const Real* const ui = up + i * P;
      Real* const bi = bp + i * dim;
      const std::size_t stride_b = D != 0 ? D : dim;
      for (std::size_t c = 0; c < stride_b; ++c) {
        Real v = bi[c];
        for (std::size_t j = P; j-- > 0;) v -= ui[j] * bi[(j + 1) * stride_b + c];
        bi[c] = v;
      }
    }
    return true;
  };
  const bool done = isa_invoke(sweep);
  if (done) cp.resize(m * dim);
  return done;
}

/// interpolate_unpivoted for knots.degree() in 2..7 (P at compile time) and dim 1..3 (D at
/// compile time); false for other degrees and dimensions (the caller's pivoting solver runs:
/// the surface constructors, whose passes interpolate many columns at once, keep its bits).
template <std::floating_point Real, class Ends>
[[nodiscard]] bool interpolate_unpivoted_any(const knot_vector<Real>& knots,
                                             std::span<const Real> x, std::span<const Real> y,
                                             std::size_t dim, const Ends& start, const Ends& end,
                                             std::vector<Real>& cp) {
  const auto by_dim = [&]<std::size_t P>() {
    switch (dim) {
      case 1:
        return interpolate_unpivoted<Real, P, 1>(knots, x, y, dim, start, end, cp);
      case 2:
        return interpolate_unpivoted<Real, P, 2>(knots, x, y, dim, start, end, cp);
      case 3:
        return interpolate_unpivoted<Real, P, 3>(knots, x, y, dim, start, end, cp);
      default:
        return false;
    }
  };
  switch (knots.degree()) {
    case 2:
      return by_dim.template operator()<2>();
    case 3:
      return by_dim.template operator()<3>();
    case 4:
      return by_dim.template operator()<4>();
    case 5:
      return by_dim.template operator()<5>();
    case 6:
      return by_dim.template operator()<6>();
    case 7:
      return by_dim.template operator()<7>();
    default:
      return false;
  }
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
