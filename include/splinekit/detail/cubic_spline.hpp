// SPDX-License-Identifier: MIT
#pragma once
// The construction of cubic_spline.hpp: the end-condition checks, the streaming two-pass
// solve of the non-periodic spline (and, for long inputs, its lanes: cubic_lanes.hpp), the
// periodic solve, and the parameters of curves. Included by <splinekit/cubic_spline.hpp>
// after cubic_end, which it uses; not on its own. Not API.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/cubic_lanes.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/detail/ppoly.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/tridiagonal.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

template <scalar Real>
void require_end_value(const cubic_end<Real>& e, std::size_t cols, std::string_view which) {
  if (e.kind != cubic_end_kind::first_derivative && e.kind != cubic_end_kind::second_derivative) {
    if (!e.value.empty())
      throw invalid_input(cat(which,
                              " end condition: a value was given, but only "
                              "first_derivative and second_derivative take one"));
    return;
  }
  if (!e.value.empty() && e.value.size() != cols)
    throw invalid_input(cat(which, " end condition has ", e.value.size(), " values, but y has ",
                            cols,
                            " columns (give one per column, or none "
                            "for zero)"));
  require_finite(std::span<const Real>(e.value), cat(which, " end value"));
}

template <scalar Real>
[[nodiscard]] Real end_value(const cubic_end<Real>& e, std::size_t c) {
  return e.value.empty() ? Real(0) : e.value[c];
}

/// The non-periodic cubic spline in two streaming passes, with no storage beyond the result:
/// (1) Thomas' forward elimination, each row's dx and chord slopes computed on the fly,
/// appending segment k's y values, forward-substituted right-hand sides (a_1, where the node
/// slope s_k belongs), chord slopes (a_2) and the row's ratio upper / pivot (a_3 of column 0)
/// to the reserved coefficient storage, 64 rows at a time from a small buffer (no zero fill;
/// no call inside the row loop, so its two division chains stay in registers), and x_k to
/// the breakpoints' copy;
/// (2) back substitution from the last node in blocks of segments: the block's slopes (the
/// dependency chain), then its Hermite coefficients over the scratch values (independent
/// segments, whose divisions overlap). Every operation, and its order, is that of assembling
/// the three diagonals and calling solve_tridiagonal then hermite_ppoly, so the results are
/// bit for bit the same. C > 0 fixes the column count at compile time (0: `columns`). lo and
/// hi are non-periodic (after the n = 1 reductions) and valid, and y has x.size() * columns
/// values; x and y themselves are checked on the way (x finite and strictly increasing, y
/// finite): when they fail, or a pivot does, `validate()` runs the full input checks first,
/// so that the error is the one the separate checks throw. Long inputs (float and double,
/// 1..3 columns) run rows 1..n and the back substitution in cubic_lanes instead,
/// with the same results bit for bit.
template <std::size_t C, scalar Real, class Validate>
[[nodiscard]] ppoly<Real> cubic_spline_stream(std::span<const Real> x, uninit_vector<Real> owned_x,
                                              std::span<const Real> y, std::size_t columns,
                                              const cubic_end<Real>& lo, const cubic_end<Real>& hi,
                                              const cubic_lane_tuning& tuning,
                                              Validate&& validate) {
  using kind = cubic_end_kind;
  const std::size_t cols = C ? C : columns;
  const std::size_t n = x.size() - 1, m = n + 1, seg = 4 * cols;
  const Real two(2), three(3), half = Real(1) / Real(2);
  const bool parabola = n == 2 && lo.kind == kind::not_a_knot && hi.kind == kind::not_a_knot;
  bool ok = finite_value(x[0]) && finite_value(x[n]);
  for (std::size_t c = 0; c < cols; ++c) ok = ok && finite_value(y[c]);
  auto slope = [&](std::size_t k, std::size_t c, const Real& h) {
    const Real y1 = y[(k + 1) * cols + c];
    ok &= finite_value(y1);
    return (y1 - y[k * cols + c]) / h;
  };
  uninit_vector<Real> coef;
  coef.reserve(n * seg);
  const bool copy_x = owned_x.empty();
  if (copy_x) owned_x.reserve(m);
  // Per-row scratch, by value so that the chains stay in registers: chord slopes of segments
  // i - 1 and i, right-hand sides of rows i - 1 and i (C = 0: small heap vectors).
  using small = std::conditional_t<(C > 0), std::array<Real, (C > 0 ? C : 1)>, std::vector<Real>>;
  small sp{}, sc{}, rp{}, rn{};
  if constexpr (C == 0) {
    sp.resize(cols);
    sc.resize(cols);
    rp.resize(cols);
    rn.resize(cols);
  }
  Real prev_ratio(0);
  // Rows are written to a small buffer (L1-resident, so the row loop keeps its chains in
  // registers) and appended to the reserved storage `rows` at a time.
  constexpr std::size_t rows = 64;
  using staging =
      std::conditional_t<(C > 0), std::array<Real, rows * 4 * (C > 0 ? C : 1)>, std::vector<Real>>;
  staging fb{};
  if constexpr (C == 0) fb.resize(rows * seg);
  std::size_t staged = 0, first = 0;  // rows in the buffer, index of the first
  auto flush = [&] {
    coef.insert(coef.end(), fb.data(), fb.data() + staged * seg);
    if (copy_x)
      owned_x.insert(owned_x.end(), x.begin() + static_cast<std::ptrdiff_t>(first),
                     x.begin() + static_cast<std::ptrdiff_t>(first + staged));
    first += staged;
    staged = 0;
  };
  // One row: eliminate, then stage segment i's values (y, right-hand sides, chord slopes,
  // ratio, zeros).
  auto row = [&](std::size_t i, const Real& lower, const Real& diag, const Real& upper,
                 auto&& rhs) {
    Real ratio(0);
    const Real piv = thomas_row(i, m, lower, diag, upper, prev_ratio, ratio);
    for (std::size_t c = 0; c < cols; ++c) {
      Real v = rhs(c);
      if (i > 0) v -= lower * rp[c];
      rn[c] = v / piv;
    }
    if (i < n) {
      Real* r = fb.data() + staged * seg;
      for (std::size_t c = 0; c < cols; ++c) {
        r[c] = y[i * cols + c];
        r[cols + c] = rn[c];
        r[2 * cols + c] = sc[c];
        r[3 * cols + c] = Real(0);
      }
      r[3 * cols] = ratio;  // slot a_3, column 0
      ++staged;             // the caller flushes a full buffer
    }
    std::swap(rp, rn);
    prev_ratio = ratio;
  };

  try {
    // Row 0.
    const Real dx0 = x[1] - x[0];
    ok &= dx0 > Real(0);
    for (std::size_t c = 0; c < cols; ++c) sc[c] = slope(0, c, dx0);
    if (parabola) {
      row(0, Real(0), Real(1), Real(1), [&](std::size_t c) { return two * sc[c]; });
    } else {
      switch (lo.kind) {
        case kind::first_derivative:
          row(0, Real(0), Real(1), Real(0), [&](std::size_t c) { return end_value(lo, c); });
          break;
        case kind::natural:
        case kind::second_derivative:
          // 2 s_0 + s_1 = 3 slope_0 - s''(x_0) h_0 / 2
          row(0, Real(0), two, Real(1),
              [&](std::size_t c) { return three * sc[c] - half * end_value(lo, c) * dx0; });
          break;
        default: {  // not-a-knot (n >= 2): s''' continuous at x_1, s_2 eliminated with row 1
          const Real d = x[2] - x[0];
          const Real dx1 = x[2] - x[1];
          row(0, Real(0), dx1, d, [&](std::size_t c) {
            return ((dx0 + two * d) * dx1 * sc[c] + dx0 * dx0 * slope(1, c, dx1)) / d;
          });
          break;
        }
      }
    }
    Real dxp = dx0;
    // Row n (sc: the slope of segment n - 1, dxp = dx_{n-1}).
    auto last_row = [&] {
      if (parabola) {
        row(n, Real(1), Real(1), Real(0), [&](std::size_t c) { return two * sc[c]; });
        return;
      }
      switch (hi.kind) {
        case kind::first_derivative:
          row(n, Real(0), Real(1), Real(0), [&](std::size_t c) { return end_value(hi, c); });
          break;
        case kind::natural:
        case kind::second_derivative:
          // s_{n-1} + 2 s_n = 3 slope_{n-1} + s''(x_n) h_{n-1} / 2
          row(n, Real(1), two, Real(0),
              [&](std::size_t c) { return three * sc[c] + half * end_value(hi, c) * dxp; });
          break;
        default: {  // not-a-knot at x_{n-1}
          const Real d = x[n] - x[n - 2];
          const Real dxm = x[n - 1] - x[n - 2];
          row(n, d, dxm, Real(0), [&](std::size_t c) {
            return (dxp * dxp * slope(n - 2, c, dxm) + (two * d + dxp) * dxm * sc[c]) / d;
          });
          break;
        }
      }
    };
#ifdef SPLINEKIT_CUBIC_LANES
    // Long inputs: the lanes (bit for bit these rows; see cubic_lanes).
    if constexpr (C > 0 && (std::is_same_v<Real, double> || std::is_same_v<Real, float>)) {
      if (!parabola && cubic_lanes_apply(tuning, m)) {
        const bool ok0 = ok;
        unsigned lbad = 0;
        const Real ratio0 = prev_ratio;
        const small rn0 = rp, sc0 = sc;
        const Real dxp0 = dxp;
        auto tail_row = [&](const Real& pr, const Real* rl, const Real* sl, const Real& h,
                            Real* out) {
          prev_ratio = pr;
          for (std::size_t c = 0; c < cols; ++c) {
            rp[c] = rl[c];
            sc[c] = sl[c];
          }
          dxp = h;
          last_row();
          for (std::size_t c = 0; c < cols; ++c) out[c] = rp[c];
        };
        cubic_lanes<C, Real> lanes(x, y, coef, copy_x ? &owned_x : nullptr, tuning, ok, lbad);
        if (lanes.run(ratio0, rn0.data(), tail_row)) {
          if (!ok) validate();
          if (lbad == 0) {
            if (copy_x) owned_x.push_back(x[n]);
            return ppoly<Real>(ppoly_trusted{}, std::move(owned_x), std::move(coef), 4, cols);
          }
          // A coefficient is not finite: the lanes multiply by 1 / h always, which is not
          // normal on spans below 1 / max (a flat one gives 0 * inf); the serial sweep's
          // Hermite step divides there, and reports coefficients that really overflow.
          prev_ratio = ratio0;
          rp = rn0;
          sc = sc0;
          dxp = dxp0;
        }
        coef.clear();  // or a pivot of rows 1..n-1 failed: the serial sweep reports it
        if (copy_x) owned_x.clear();
        ok = ok0;
      }
    }
#endif
    // Interior rows 1..n-1: lower dx_i, diagonal 2 (dx_{i-1} + dx_i), upper dx_{i-1}.
    // In runs that fill the buffer, with no call inside (the chains stay in registers).
    for (std::size_t i = 1; i < n;) {
      for (const std::size_t stop = std::min(n, i + (rows - staged)); i < stop; ++i) {
        std::swap(sp, sc);
        const Real dxi = x[i + 1] - x[i];
        ok &= dxi > Real(0);
        for (std::size_t c = 0; c < cols; ++c) sc[c] = slope(i, c, dxi);
        row(i, dxi, two * (dxp + dxi), dxp,
            [&](std::size_t c) { return three * (dxi * sp[c] + dxp * sc[c]); });
        dxp = dxi;
      }
      if (staged == rows) {
        flush();
        // Ask for the storage two buffers ahead now (reserved: the addresses are the
        // vector's), so that the next flushes find their lines on the way (it pays when the
        // memory is contended, and costs nothing when it is not: docs/benchmarks.md).
        const std::size_t ahead = std::min(coef.capacity(), coef.size() + 2 * rows * seg);
        constexpr std::size_t line = sizeof(Real) < 64 ? 64 / sizeof(Real) : 1;
        for (std::size_t q = ahead > rows * seg ? ahead - rows * seg : 0; q < ahead; q += line)
          prefetch_write(coef.data() + q);
      }
    }
    last_row();
  } catch (const numerical_error&) {
    validate();  // invalid input is what the separate checks would have reported first
    throw;
  }
  flush();
  if (!ok) validate();
  if (copy_x) owned_x.push_back(x[n]);
  // Back substitution from node n - 1 down, `block` segments at a time: the block's slopes
  // (s[j] is s_{k0 + j}, s[len] the next block's s_{k0}, node n's at first: rp, the last
  // right-hand side), then the block's coefficients. Small enough that a block's vectorized
  // coefficient loop and the next block's chain fit in the out-of-order window together
  // (32 measured faster than 16 and 64: docs/benchmarks.md).
  constexpr std::size_t block = 32;
  using slopes = std::conditional_t<(C > 0), std::array<Real, (block + 1) * (C > 0 ? C : 1)>,
                                    std::vector<Real>>;
  slopes s{};
  if constexpr (C == 0) s.resize((block + 1) * cols);
  std::size_t len = std::min(block, n);
  for (std::size_t c = 0; c < cols; ++c) s[len * cols + c] = rp[c];  // node n
  unsigned bad = 0;
  Real* const a = coef.data();
  const Real* const xs = owned_x.data();
  for (std::size_t end = n; end > 0;) {
    const std::size_t k0 = end - len;
    for (std::size_t j = len; j-- > 0;) {
      const Real* r = a + (k0 + j) * seg;
      const Real ratio = r[3 * cols];
      for (std::size_t c = 0; c < cols; ++c)
        s[j * cols + c] = r[cols + c] - ratio * s[(j + 1) * cols + c];
    }
    for (std::size_t j = 0; j < len; ++j) {
      Real* r = a + (k0 + j) * seg;
      const Real h = xs[k0 + j + 1] - xs[k0 + j];
      for (std::size_t c = 0; c < cols; ++c) {
        const Real chord = r[2 * cols + c];
        if (hermite_underflows(h, chord, s[j * cols + c], s[(j + 1) * cols + c]))
          throw_hermite_underflow("cubic_spline", k0 + j, xs[k0 + j], xs[k0 + j + 1]);
        hermite_segment_from_slope(h, Real(r[c]), chord, s[j * cols + c], s[(j + 1) * cols + c],
                                   r + c, cols);
        bad |= static_cast<unsigned>(!finite_value(r[cols + c])) |
               static_cast<unsigned>(!finite_value(r[2 * cols + c])) |
               static_cast<unsigned>(!finite_value(r[3 * cols + c]));
      }
    }
    end = k0;
    const std::size_t next = std::min(block, end);
    for (std::size_t c = 0; c < cols; ++c) s[next * cols + c] = s[c];
    len = next;
  }
  // Coefficients can overflow for valid input (a huge value over a tiny span): reported as
  // numerical_error naming the first such segment.
  if (bad != 0)
    return checked_hermite_ppoly(std::move(owned_x), std::move(coef), cols, "cubic_spline");
  return ppoly<Real>(ppoly_trusted{}, std::move(owned_x), std::move(coef), 4, cols);
}

/// cubic_spline with the breakpoints optionally owned: when `owned_x` is not empty it holds
/// the same values as x (x may view its buffer: the storage is moved, never reallocated) and
/// becomes the result's breakpoints instead of a copy.
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline_impl(std::span<const Real> x, uninit_vector<Real> owned_x,
                                            std::span<const Real> y, std::size_t columns,
                                            const cubic_end<Real>& left,
                                            const cubic_end<Real>& right,
                                            const cubic_lane_tuning& tuning = {}) {
  using kind = cubic_end_kind;
  const std::size_t cols = columns;
  const bool periodic = left.kind == kind::periodic || right.kind == kind::periodic;
  // The non-periodic construction checks x and y as it reads them (cubic_spline_stream);
  // what it cannot see is checked here, and every failure first runs the checks in their
  // documented order, so that the error reported is always the first of them.
  auto validate = [&] { require_function_data(x, y, cols, 2, "cubic_spline"); };
  if (periodic || cols == 0 || x.size() < 2 || y.size() != x.size() * cols) validate();
  try {
    require_end_value(left, cols, "left");
    require_end_value(right, cols, "right");
  } catch (const invalid_input&) {
    validate();
    throw;
  }
  if (periodic && !(left.kind == kind::periodic && right.kind == kind::periodic))
    throw invalid_input(
        "cubic_spline: a periodic end condition must be given at both ends, not only one");
  const std::size_t n = x.size() - 1;  // segments
  if (periodic)
    for (std::size_t c = 0; c < cols; ++c)
      if (!(y[c] == y[n * cols + c]))
        throw invalid_input(
            cat("cubic_spline: periodic ends need the first and last "
                "values equal, but y[0][",
                c, "] = ", y[c], " and y[", n, "][", c, "] = ", y[n * cols + c]));

  // SciPy's reductions for very short data.
  cubic_end<Real> lo = left, hi = right;
  if (n == 1) {
    std::vector<Real> chord(cols);
    for (std::size_t c = 0; c < cols; ++c) chord[c] = (y[cols + c] - y[c]) / (x[1] - x[0]);
    if (lo.kind == kind::not_a_knot || lo.kind == kind::periodic)
      lo = cubic_end<Real>::first_derivative(chord);
    if (hi.kind == kind::not_a_knot || hi.kind == kind::periodic)
      hi = cubic_end<Real>::first_derivative(chord);
  }
  if (!(periodic && n >= 2)) {
    auto s = [&] {
      switch (cols) {
        case 1:
          return cubic_spline_stream<1>(x, std::move(owned_x), y, cols, lo, hi, tuning, validate);
        case 2:
          return cubic_spline_stream<2>(x, std::move(owned_x), y, cols, lo, hi, tuning, validate);
        case 3:
          return cubic_spline_stream<3>(x, std::move(owned_x), y, cols, lo, hi, tuning, validate);
        default:
          return cubic_spline_stream<0>(x, std::move(owned_x), y, cols, lo, hi, tuning, validate);
      }
    }();
    pin_last_key(s, y.subspan(n * cols, cols));  // the last key exactly (detail/ppoly.hpp)
    return s;
  }

  std::vector<Real> dx(n), slope(n * cols);
  for (std::size_t k = 0; k < n; ++k) {
    dx[k] = x[k + 1] - x[k];
    for (std::size_t c = 0; c < cols; ++c)
      slope[k * cols + c] = (y[(k + 1) * cols + c] - y[k * cols + c]) / dx[k];
  }
  const Real two(2), three(3);
  std::vector<Real> s((n + 1) * cols);  // the node slopes, solved for in place
  // Periodic: unknowns s_0..s_{n-1} (s_n = s_0); row i ties segments i - 1 (cyclically) and i.
  std::vector<Real> lower(n), diag(n), upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t im = (i + n - 1) % n;
    lower[i] = dx[i];
    diag[i] = two * (dx[im] + dx[i]);
    upper[i] = dx[im];
    for (std::size_t c = 0; c < cols; ++c)
      s[i * cols + c] = three * (dx[i] * slope[im * cols + c] + dx[im] * slope[i * cols + c]);
  }
  if (n == 2) {
    // Both off-diagonal entries of each row hit the same unknown: s_0 = s_1 = r / (3 (h0+h1)).
    for (std::size_t c = 0; c < cols; ++c) {
      const Real t = s[c] / (three * (dx[0] + dx[1]));
      s[c] = t;
      s[cols + c] = t;
    }
  } else {
    solve_cyclic_tridiagonal(std::move(lower), std::move(diag), std::move(upper),
                             std::span<Real>(s.data(), n * cols), cols);
  }
  for (std::size_t c = 0; c < cols; ++c) s[n * cols + c] = s[c];
  if (owned_x.empty()) return hermite_ppoly(x, y, std::span<const Real>(s), cols, "cubic_spline");
  return hermite_ppoly(std::move(owned_x), y, std::span<const Real>(s), cols, "cubic_spline");
}

/// cubic_spline_curve: the points checked, their parameters, and the spline through them
/// (`tuning`: the lanes' knobs, as in cubic_spline_impl).
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve_impl(std::span<const Real> points, std::size_t dim,
                                                  parameterization kind,
                                                  const cubic_end<Real>& left,
                                                  const cubic_end<Real>& right,
                                                  const cubic_lane_tuning& tuning = {}) {
  auto t = curve_parameters(points, dim, kind);  // checks the points; over [0, 1]
  const std::span<const Real> tv(t);  // the result's breakpoints: a copy in its own storage
  return cubic_spline_impl(tv, uninit_vector<Real>(t.begin(), t.end()), points, dim, left, right,
                           tuning);
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
