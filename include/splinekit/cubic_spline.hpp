// SPDX-License-Identifier: MIT
#pragma once
// Interpolating C2 cubic splines through n + 1 points — the scope text's 4n equations — with
// natural, first-derivative, second-derivative, not-a-knot, periodic or mixed end conditions,
// solved in O(n) for the node slopes (tridiagonal; cyclic for periodic). Functions y(x) with
// one or many columns, and parametric curves in N-D. Results are ppoly<Real> (order 4).

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/detail/tridiagonal.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/point.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// The kinds of end condition of a cubic spline.
enum class cubic_end_kind {
  not_a_knot,         ///< s''' continuous at the second (second-to-last) node; SciPy's default
  natural,            ///< s'' = 0 at the end (the scope text's natural spline)
  first_derivative,   ///< s' = value at the end ("clamped"; value 0 is SciPy's 'clamped')
  second_derivative,  ///< s'' = value at the end
  periodic            ///< s', s'' equal at both ends; needs y_0 == y_n; both ends periodic
};

/// One end condition of a cubic spline: a kind and, for the derivative kinds, one value per
/// column (empty means zero in every column).
///
///     auto left = splinekit::cubic_end<double>::first_derivative({1.0});
///     auto right = splinekit::cubic_end<double>::second_derivative({-2.0});
template <scalar Real>
struct cubic_end {
  cubic_end_kind kind = cubic_end_kind::not_a_knot;
  std::vector<Real> value{};

  [[nodiscard]] static cubic_end not_a_knot() { return {cubic_end_kind::not_a_knot, {}}; }
  [[nodiscard]] static cubic_end natural() { return {cubic_end_kind::natural, {}}; }
  [[nodiscard]] static cubic_end periodic() { return {cubic_end_kind::periodic, {}}; }
  /// s' = v (one value per column; empty: zero slope, SciPy's 'clamped').
  [[nodiscard]] static cubic_end first_derivative(std::vector<Real> v = {}) {
    return {cubic_end_kind::first_derivative, std::move(v)};
  }
  /// s'' = v (one value per column; empty: zero, the same as natural()).
  [[nodiscard]] static cubic_end second_derivative(std::vector<Real> v = {}) {
    return {cubic_end_kind::second_derivative, std::move(v)};
  }
};

namespace detail {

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

/// True when v is finite, in a form that vectorizes (no classification call); exact types
/// are always finite.
template <scalar Real>
[[nodiscard]] inline bool finite_value(const Real& v) {
  if constexpr (std::floating_point<Real>) {
    return std::fabs(v) <= std::numeric_limits<Real>::max();
  } else {
    (void)v;
    return true;
  }
}

/// Knobs of the lane construction in cubic_spline_stream (not part of the API: tests shrink
/// them to force every recomputation path).
struct cubic_lane_tuning {
  std::size_t lane_rows = 512;    ///< K: rows per lane and block (a block has 8 K rows)
  std::size_t warmup = 48;        ///< rows a lane's forward chain starts before its first row
  std::size_t back_warmup = 48;   ///< rows a lane's back substitution starts past its last (<= K)
  std::size_t min_points = 4096;  ///< fewer points: the serial sweep
  /// Coefficient arrays of at least this many bytes are written with streaming stores (they
  /// would not stay in the caches anyway); smaller ones stay in the caches for their first use.
  std::size_t stream_bytes = std::size_t(4) << 20;
};
inline cubic_lane_tuning cubic_lane_knobs{};

#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)
#define SPLINEKIT_CUBIC_LANES 1
/// The lanes' vector types: 8 values (GCC and Clang vector extensions).
typedef double cubic_lanes_d __attribute__((vector_size(8 * sizeof(double))));
typedef float cubic_lanes_f __attribute__((vector_size(8 * sizeof(float))));
template <class Real>
using cubic_lanes_vec =
    std::conditional_t<std::is_same_v<Real, double>, cubic_lanes_d, cubic_lanes_f>;

/// Bit-for-bit equality (so that -0 and +0 differ, as their later rows may).
template <class Real>
[[nodiscard]] inline bool same_bits(const Real& a, const Real& b) {
  return std::memcmp(&a, &b, sizeof(Real)) == 0;
}

/// The interior rows 1..n-1, row n and the back substitution of cubic_spline_stream, for
/// floating-point Real and C columns, with the serial chains of Thomas' algorithm split
/// across 8 lanes of a vector: rows go in blocks of 8 K; lane p of a block runs rows
/// [p K, (p + 1) K) of it, its forward chain started W rows early from a guessed state (the
/// recurrences contract: ratio by <= 1/8 a row, the right-hand sides by <= 2/3), and is
/// verified: when its state at the row before its first equals, bit for bit, the true one
/// (the previous lane's), every later row is what the serial sweep computes from the true
/// state, because the same operations run on the same values; otherwise the lane is
/// recomputed serially from the true state. The back substitution (contracting by the
/// ratio < 1/2) runs the same way in the lanes, each from a guess `back_warmup` rows past
/// its end; a lane's value at the next lane's first row is checked against that lane's, the
/// last lane's against the next block's once that is known (from the exact end, right to
/// left, at the end: a block whose guess was wrong is recomputed serially, forward from its
/// stored start state). Every recomputation runs the same step code on broadcast values, so
/// that lanes and recomputations round (and contract multiply-adds) alike. Segments are
/// appended to `coef` (reserved; 64 at a time, segment 0 last), breakpoints to `xcopy`
/// (when given), and the lines a block writes and the next reads are prefetched while its
/// forward chains run. `ratio0`, `rn0`: row 0's state; `last_row(prev_ratio, rp, sc, dxp, rn)`
/// runs row n (the end condition) as the serial code does. Returns false, with nothing to
/// keep, when a pivot of rows 1..n-1 fails: the caller then runs the serial sweep, which
/// reports it.
template <std::size_t C, class Real, class LastRow>
[[nodiscard]] bool cubic_spline_lanes(std::span<const Real> x, std::span<const Real> y,
                                      const Real& ratio0, const Real* rn0,
                                      uninit_vector<Real>& coef, uninit_vector<Real>* xcopy,
                                      bool& ok, unsigned& bad, LastRow&& last_row) {
  constexpr std::size_t P = 8, seg = 4 * C;
  using V = cubic_lanes_vec<Real>;
  using M = decltype(V{} > V{});
  const std::size_t n = x.size() - 1;
  const cubic_lane_tuning kn = cubic_lane_knobs;
  auto up8 = [](std::size_t v) { return (v + 7) / 8 * 8; };
  const std::size_t K = up8(std::max<std::size_t>(kn.lane_rows, 1)), W = kn.warmup,
                    WB = std::min(kn.back_warmup, K), PK = P * K;
  const std::size_t Q = (n - 1 - WB) / PK;  // full blocks; the caller makes n - 1 > WB + PK
  const std::size_t L = W + 1 + PK + WB;    // rows of a block's natural-order inputs
  const std::size_t Lp = L + 8;             // with room for the transposes' last columns
  const Real three(3), tiny = Real(4) * std::numeric_limits<Real>::epsilon();
  const M absm = ~(M)(-V{});  // all bits but the sign
  auto splat = [](const Real& s, V& v) { v = V{s, s, s, s, s, s, s, s}; };
  // One forward row in every lane (the serial sweep's thomas_row and right-hand sides):
  // lower lo, upper up, right-hand sides rh; state r (ratio) and rp; failing pivots into bm.
  auto fwd = [&](const V& lo, const V& up, const V* rh, V& r, V* rp, M& bm) {
    // 2 (up + lo) as a sum, the same value: no second product that a multiply-add could
    // absorb instead of lo * r, so that every copy of this code contracts alike.
    const V sum = up + lo, diag = sum + sum;
    V piv = diag;
    piv -= lo * r;
    const V scale = (V)((M)diag & absm) + (V)((M)lo & absm) + (V)((M)up & absm);
    bm |= ~((V)((M)piv & absm) > tiny * scale);
    r = up / piv;
    for (std::size_t c = 0; c < C; ++c) {
      V v = rh[c];
      v -= lo * rp[c];
      rp[c] = v / piv;
    }
  };
  auto back = [](const V& rr, const V& nn, V& s) { s = nn - rr * s; };

  // Buffers, allocated once: natural-order inputs of a block (column planes), lane layout.
  const std::size_t J = W + K, Jp = up8(J + 1);  // steps of a lane
  std::vector<Real> nat(Lp * (1 + 2 * C) + (PK + 1) * C + (1 + C) * WB);
  Real* const hN = nat.data();     // h of row B0 - W - 1 + t
  Real* const slN = hN + Lp;       // [C][Lp]: chord slopes
  Real* const rhN = slN + Lp * C;  // [C][Lp]: right-hand sides
  Real* const sN = rhN + Lp * C;   // [C][PK + 1]: the block's slopes s, and the next block's first
  Real* const lookR = sN + (PK + 1) * C;  // forward rows past the block (lane 7's back warmup)
  Real* const lookN = lookR + WB;         // [t * C + c]
  std::vector<V> lane(Jp * (1 + C) + (J + 1) * (1 + C) + K * C);
  V* const LH = lane.data();           // [Jp]: h of the row before step j, then step j's
  V* const LB = LH + Jp;               // [C][Jp]: step j's right-hand side inputs
  V* const LR = LB + Jp * C;           // [J + 1]: ratio after step j - 1 (LR[0]: the guess)
  V* const LN = LR + (J + 1);          // [C][J + 1]: right-hand sides after step j - 1
  V* const LS = LN + (J + 1) * C;      // [C][K]: slopes of the lanes' rows
  const std::size_t tc = PK + WB + 2;  // tail capacity (>= its rows + 1, and >= PK)
  std::vector<Real> tail(tc * (2 + 3 * C));
  Real* const tR = tail.data();
  Real* const tH = tR + tc;
  Real* const tN = tH + tc;                   // [u * C + c]
  Real* const tSl = tN + tc * C;              // [C][tc]
  Real* const tS = tSl + tc * C;              // [C][tc]
  std::vector<Real> blocks(Q * (1 + 3 * C));  // per block: start state (ratio, rn), g, v
  Real* const fsR = blocks.data();
  Real* const fsN = fsR + Q;
  Real* const gq = fsN + Q * C;
  Real* const vq = gq + Q * C;

  // 8 x 8 transpose in place: r[i][k] -> r[k][i].
  auto transpose = [](V* r) {
    V t[8], u[8];
    for (std::size_t i = 0; i < 8; i += 2) {
      t[i] = __builtin_shufflevector(r[i], r[i + 1], 0, 8, 2, 10, 4, 12, 6, 14);
      t[i + 1] = __builtin_shufflevector(r[i], r[i + 1], 1, 9, 3, 11, 5, 13, 7, 15);
    }
    for (std::size_t i = 0; i < 8; i += 4)
      for (std::size_t k = 0; k < 2; ++k) {
        u[i + k] = __builtin_shufflevector(t[i + k], t[i + k + 2], 0, 1, 8, 9, 4, 5, 12, 13);
        u[i + k + 2] = __builtin_shufflevector(t[i + k], t[i + k + 2], 2, 3, 10, 11, 6, 7, 14, 15);
      }
    // u[k]: columns k and k + 4 of rows 0-3 (u[k + 4]: of rows 4-7)
    for (std::size_t k = 0; k < 4; ++k) {
      r[k] = __builtin_shufflevector(u[k], u[k + 4], 0, 1, 2, 3, 8, 9, 10, 11);
      r[k + 4] = __builtin_shufflevector(u[k], u[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
    }
  };
  // Lane layout: dst[j][p] = src[p * K + j], j < cnt (rounded up to 8; src has room).
  auto to_lanes = [&](const Real* src, V* dst, std::size_t cnt) {
    for (std::size_t j0 = 0; j0 < cnt; j0 += 8) {
      V r[8];
      for (std::size_t p = 0; p < P; ++p) std::memcpy(&r[p], src + p * K + j0, sizeof(V));
      transpose(r);
      for (std::size_t k = 0; k < 8; ++k) dst[j0 + k] = r[k];
    }
  };

  // Natural-order inputs of rows B0 - W - 1 .. B0 + PK + WB - 1 (rows before 0: stand-ins).
  auto natural = [&](std::size_t B0) {
    const std::ptrdiff_t r0 = static_cast<std::ptrdiff_t>(B0) - static_cast<std::ptrdiff_t>(W) - 1;
    std::size_t t0 = 0;
    for (; r0 + static_cast<std::ptrdiff_t>(t0) < 0; ++t0) {
      hN[t0] = Real(1);
      for (std::size_t c = 0; c < C; ++c) slN[c * Lp + t0] = rhN[c * Lp + t0] = Real(0);
    }
    const std::size_t b = static_cast<std::size_t>(r0 + static_cast<std::ptrdiff_t>(t0));
    const Real* xb = x.data() + b;
    const Real* yb = y.data() + b * C;
    const std::size_t cnt = L - t0;
    unsigned good = 1;
    Real* h = hN + t0;
    for (std::size_t t = 0; t < cnt; ++t) {
      h[t] = xb[t + 1] - xb[t];
      good &= static_cast<unsigned>(h[t] > Real(0));
    }
    for (std::size_t c = 0; c < C; ++c) {
      Real* sl = slN + c * Lp + t0;
      for (std::size_t t = 0; t < cnt; ++t) {
        const Real y1 = yb[(t + 1) * C + c];
        good &= static_cast<unsigned>(finite_value(y1));
        sl[t] = (y1 - yb[t * C + c]) / h[t];
      }
    }
    std::size_t t1 = std::max<std::size_t>(t0, 1);
    if (b == 0) {  // row 0: its right-hand side is the end condition's, not used here
      for (std::size_t c = 0; c < C; ++c) rhN[c * Lp + t0] = Real(0);
      t1 = std::max(t1, t0 + 1);
    }
    for (std::size_t c = 0; c < C; ++c) {
      const Real* sl = slN + c * Lp;
      Real* rh = rhN + c * Lp;
      for (std::size_t t = t1; t < L; ++t) rh[t] = three * (hN[t] * sl[t - 1] + hN[t - 1] * sl[t]);
    }
    ok = ok && good != 0;
  };

  // Long coefficient arrays are written with streaming stores (no read of the lines first),
  // and not in one burst after each block: a block's coefficients go to `pend` (in L2), and
  // the next block's forward chains, bound by their divisions while the memory idles, stream
  // them out a few lines a step (W3 build 9.3 -> 8.0 ms). Coefficients of the tail and of the
  // verification's recomputations, written after everything pending, go to `coef` directly.
  const bool stream = can_stream<Real>() && n * seg * sizeof(Real) >= kn.stream_bytes;
  std::vector<Real> pend(stream ? PK * seg : 0);
  std::size_t pend_base = 0, pend_at = 0, pend_end = 0;  // coef[pend_at, pend_end) still in pend
  constexpr std::size_t per_line = 64 / sizeof(Real);
  const std::size_t line_off = (reinterpret_cast<std::uintptr_t>(coef.data()) / sizeof(Real)) %
                               per_line;  // coef.data() is reserved: it does not move
  // Streams at least `values` more values (up to a line boundary of coef), or the rest.
  auto drain = [&](std::size_t values) {
    if (pend_at >= pend_end) return;
    const std::size_t want = (pend_at + values + line_off + per_line - 1) / per_line * per_line;
    const std::size_t e = std::min(pend_end, want - line_off);
    stream_copy(coef.data() + pend_at, pend.data() + (pend_at - pend_base), e - pend_at);
    pend_at = e;
  };
  const std::size_t drain_step = (PK * seg + W + K - 1) / (W + K);  // per forward step

  // Hermite coefficients of segments B0 .. B0 + cnt - 1 from h[u], slopes sl[c * ls + u]
  // and s[c * ss + u] (u <= cnt), into `coef` (sized at the start, not filled), or, with
  // `to_pend`, into `pend` for streaming; with `append`, the breakpoints go to `xcopy`.
  auto hermite = [&](std::size_t B0, std::size_t cnt, const Real* h, const Real* sl, std::size_t ls,
                     const Real* s, std::size_t ss, bool append, bool to_pend) {
    unsigned nf = 0;
    const Real* const yb = y.data() + B0 * C;
    if (append && xcopy)
      xcopy->insert(xcopy->end(), x.begin() + static_cast<std::ptrdiff_t>(B0),
                    x.begin() + static_cast<std::ptrdiff_t>(B0 + cnt));
    if (to_pend) {
      pend_base = pend_at = B0 * seg;
      pend_end = (B0 + cnt) * seg;
    }
    Real* const a = to_pend ? pend.data() : coef.data() + B0 * seg;
    // By products with 1 / h only: where that is not normal a coefficient comes out
    // non-finite, and the caller reruns the serial sweep, which divides there. Likewise
    // when a chord slope or a_3 is subnormal or the span wider than 2^53 (K8's underflow
    // half, which the serial sweep tests exactly: hermite_underflows; a subnormal part of
    // a_2 beside a normal a_3 costs a_2 no relative precision).
    for (std::size_t u = 0; u < cnt; ++u) {
      const Real rh = Real(1) / h[u];
      nf |= static_cast<unsigned>(rh < Real(1.0 / 9007199254740992.0));
      for (std::size_t c = 0; c < C; ++c) {
        Real* r = a + u * seg;
        hermite_segment_by_products(rh, Real(yb[u * C + c]), Real(sl[c * ls + u]), s[c * ss + u],
                                    s[c * ss + u + 1], r + c, C);
        nf |= static_cast<unsigned>(!finite_value(r[C + c])) |
              static_cast<unsigned>(!finite_value(r[2 * C + c])) |
              static_cast<unsigned>(!finite_value(r[3 * C + c])) |
              static_cast<unsigned>(subnormal_nonzero(Real(sl[c * ls + u]))) |
              static_cast<unsigned>(subnormal_nonzero(r[3 * C + c]));
      }
    }
    bad |= nf;
  };

  // Serial forward rows (broadcast: the lanes' code) from state (r, rp) over `cnt` rows with
  // lower h[u], upper h[u - 1], right-hand sides rh[c * ls + u]; results into R[u], N[u C + c].
  auto serial_fwd = [&](V& r, V* rp, std::size_t cnt, const Real* h, const Real* rh, std::size_t ls,
                        Real* R, Real* N, M& bm) {
    for (std::size_t u = 0; u < cnt; ++u) {
      V lo, up, rv[C];
      splat(h[u], lo);
      splat(h[static_cast<std::ptrdiff_t>(u) - 1], up);
      for (std::size_t c = 0; c < C; ++c) splat(rh[c * ls + u], rv[c]);
      fwd(lo, up, rv, r, rp, bm);
      R[u] = r[0];
      for (std::size_t c = 0; c < C; ++c) N[u * C + c] = rp[c][0];
    }
  };
  // Serial back substitution from s over `cnt` rows: S[c * ss + u].
  auto serial_back = [&](V* s, std::size_t cnt, const Real* R, const Real* N, Real* S,
                         std::size_t ss) {
    for (std::size_t u = cnt; u-- > 0;) {
      V rr;
      splat(R[u], rr);
      for (std::size_t c = 0; c < C; ++c) {
        V nn;
        splat(N[u * C + c], nn);
        back(rr, nn, s[c]);
        S[c * ss + u] = s[c][0];
      }
    }
  };

  if (xcopy) xcopy->push_back(x[0]);
  coef.resize(n * seg);  // no fill (uninit_vector): every value is written below
  Real tr = ratio0, tn[C];
  for (std::size_t c = 0; c < C; ++c) tn[c] = rn0[c];

  for (std::size_t q = 0; q < Q; ++q) {
    const std::size_t B0 = 1 + q * PK;
    fsR[q] = tr;
    for (std::size_t c = 0; c < C; ++c) fsN[q * C + c] = tn[c];
    natural(B0);
    // Lane layout: lane p's step j is row B0 + p K - W + j (natural index p K + j + 1).
    to_lanes(hN, LH, J + 1);
    for (std::size_t c = 0; c < C; ++c) to_lanes(rhN + c * Lp + 1, LB + c * Jp, J);
    {
      V r{}, rp[C]{};
      M bm{};
      LR[0] = r;
      for (std::size_t c = 0; c < C; ++c) LN[c * (J + 1)] = rp[c];
      // The warmup's pivots do not count; both loops the same code, so that they round (and
      // contract multiply-adds) alike.
      auto steps = [&](std::size_t j0, std::size_t j1, auto&& each) {
        for (std::size_t j = j0; j < j1; ++j) {
          each();
          V rh[C];
          for (std::size_t c = 0; c < C; ++c) rh[c] = LB[c * Jp + j];
          fwd(LH[j + 1], LH[j], rh, r, rp, bm);
          LR[j + 1] = r;
          for (std::size_t c = 0; c < C; ++c) LN[c * (J + 1) + j + 1] = rp[c];
        }
      };
      // Meanwhile (the chain leaves the memory idle) ask for the lines this block writes
      // (reserved storage) and the next block reads, a few a step: 4 of `coef`, 1 of
      // `xcopy`, of x and, C, of y (enough for J >= K steps).
      const char* const pc = reinterpret_cast<const char*>(coef.data() + B0 * seg);
      const char* const pw = xcopy ? reinterpret_cast<const char*>(xcopy->data() + B0) : nullptr;
      const std::size_t nx = std::min(n + 1, B0 + PK), nb = std::min(n + 1, nx + PK + WB + 1) - nx;
      const char* const px = reinterpret_cast<const char*>(x.data() + nx);
      const char* const py = reinterpret_cast<const char*>(y.data() + nx * C);
      const std::size_t ec = PK * seg * sizeof(Real), ew = xcopy ? PK * sizeof(Real) : 0,
                        ex = nb * sizeof(Real), ey = nb * C * sizeof(Real);
      std::size_t oc = 0, ow = 0, ox = 0, oy = 0;
      auto prefetch = [&] {
        if (stream)
          drain(drain_step);
        else
          for (std::size_t k = 0; k < 4; ++k, oc += 64)
            if (oc < ec) __builtin_prefetch(pc + oc, 1);
        if (ow < ew) __builtin_prefetch(pw + ow, 1);
        if (ox < ex) __builtin_prefetch(px + ox, 0);
        for (std::size_t c = 0; c < C; ++c, oy += 64)
          if (oy < ey) __builtin_prefetch(py + oy, 0);
        ow += 64;
        ox += 64;
      };
      steps(0, W, prefetch);
      bm = M{};
      steps(W, J, prefetch);
      // Verify lane by lane against the true state; recompute a lane that differs.
      for (std::size_t p = 0; p < P; ++p) {
        bool match = !(q == 0 && p == 0 && W > 0) && same_bits(Real(LR[W][p]), tr);
        for (std::size_t c = 0; c < C && match; ++c)
          match = same_bits(Real(LN[c * (J + 1) + W][p]), tn[c]);
        bool pivot_bad = bm[p] != 0;
        if (!match) {
          V r1, rp1[C];
          M bm1{};
          splat(tr, r1);
          for (std::size_t c = 0; c < C; ++c) splat(tn[c], rp1[c]);
          for (std::size_t j = W; j < J; ++j) {
            V lo, up, rh[C];
            splat(LH[j + 1][p], lo);
            splat(LH[j][p], up);
            for (std::size_t c = 0; c < C; ++c) splat(LB[c * Jp + j][p], rh[c]);
            fwd(lo, up, rh, r1, rp1, bm1);
            LR[j + 1][p] = r1[0];
            for (std::size_t c = 0; c < C; ++c) LN[c * (J + 1) + j + 1][p] = rp1[c][0];
          }
          pivot_bad = bm1[0] != 0;
        }
        if (pivot_bad) return false;
        tr = LR[J][p];
        for (std::size_t c = 0; c < C; ++c) tn[c] = LN[c * (J + 1) + J][p];
      }
    }
    // The rows past the block, for the last lane's back warmup.
    {
      V r, rp[C];
      M bm{};
      splat(tr, r);
      for (std::size_t c = 0; c < C; ++c) splat(tn[c], rp[c]);
      serial_fwd(r, rp, WB, hN + W + 1 + PK, rhN + W + 1 + PK, Lp, lookR, lookN, bm);
    }
    // Back substitution in the lanes, each from a guess WB rows past its last row.
    {
      V s[C]{}, g[C];
      for (std::size_t t = WB; t-- > 0;) {
        V lr, rr;
        splat(lookR[t], lr);
        rr = __builtin_shufflevector(LR[W + t + 1], lr, 1, 2, 3, 4, 5, 6, 7, 8);
        for (std::size_t c = 0; c < C; ++c) {
          V ln, nn;
          splat(lookN[t * C + c], ln);
          nn = __builtin_shufflevector(LN[c * (J + 1) + W + t + 1], ln, 1, 2, 3, 4, 5, 6, 7, 8);
          back(rr, nn, s[c]);
        }
      }
      for (std::size_t c = 0; c < C; ++c) g[c] = s[c];
      for (std::size_t j = J; j-- > W;)
        for (std::size_t c = 0; c < C; ++c) {
          back(LR[j + 1], LN[c * (J + 1) + j + 1], s[c]);
          LS[c * K + (j - W)] = s[c];
        }
      for (std::size_t p = P - 1; p-- > 0;) {
        bool match = true;
        for (std::size_t c = 0; c < C && match; ++c)
          match = same_bits(Real(g[c][p]), Real(LS[c * K][p + 1]));
        if (match) continue;
        V s1[C];
        for (std::size_t c = 0; c < C; ++c) {
          splat(LS[c * K][p + 1], s1[c]);
          g[c][p] = LS[c * K][p + 1];
        }
        for (std::size_t j = J; j-- > W;) {
          V rr;
          splat(LR[j + 1][p], rr);
          for (std::size_t c = 0; c < C; ++c) {
            V nn;
            splat(LN[c * (J + 1) + j + 1][p], nn);
            back(rr, nn, s1[c]);
            LS[c * K + (j - W)][p] = s1[c][0];
          }
        }
      }
      for (std::size_t c = 0; c < C; ++c) {
        gq[q * C + c] = g[c][P - 1];
        vq[q * C + c] = LS[c * K][0];
        Real* sc = sN + c * (PK + 1);
        for (std::size_t u0 = 0; u0 < K; u0 += 8) {
          V r[8];
          for (std::size_t k = 0; k < 8; ++k) r[k] = LS[c * K + u0 + k];
          transpose(r);
          for (std::size_t p = 0; p < P; ++p) std::memcpy(sc + p * K + u0, &r[p], sizeof(V));
        }
        sc[PK] = g[c][P - 1];
      }
    }
    drain(PK * seg);  // the previous block's rest, before `pend` takes this one
    hermite(B0, PK, hN + W + 1, slN + W + 1, Lp, sN, PK + 1, true, stream);
  }
  drain(PK * seg);

  // The tail: rows BT .. n - 1 serially, row n (the end condition), back substitution from
  // the exact s_n.
  const std::size_t BT = 1 + Q * PK, tl = n - BT;
  {
    unsigned good = 1;
    Real hp = x[BT] - x[BT - 1];
    Real slp[C];
    for (std::size_t c = 0; c < C; ++c) slp[c] = (y[BT * C + c] - y[(BT - 1) * C + c]) / hp;
    V r, rp[C];
    M bm{};
    splat(tr, r);
    for (std::size_t c = 0; c < C; ++c) splat(tn[c], rp[c]);
    for (std::size_t u = 0; u < tl; ++u) {
      const std::size_t i = BT + u;
      const Real hi = x[i + 1] - x[i];
      good &= static_cast<unsigned>(hi > Real(0));
      tH[u] = hi;
      V lo, up, rh[C];
      for (std::size_t c = 0; c < C; ++c) {
        const Real y1 = y[(i + 1) * C + c];
        good &= static_cast<unsigned>(finite_value(y1));
        const Real sl = (y1 - y[i * C + c]) / hi;
        tSl[c * tc + u] = sl;
        splat(three * (hi * slp[c] + hp * sl), rh[c]);
        slp[c] = sl;
      }
      splat(hi, lo);
      splat(hp, up);
      fwd(lo, up, rh, r, rp, bm);
      tR[u] = r[0];
      for (std::size_t c = 0; c < C; ++c) tN[u * C + c] = rp[c][0];
      hp = hi;
    }
    ok = ok && good != 0;
    if (bm[0] != 0) return false;
    Real rl[C], rn[C];
    for (std::size_t c = 0; c < C; ++c) rl[c] = rp[c][0];
    last_row(Real(r[0]), rl, slp, hp, rn);
    V s[C];
    for (std::size_t c = 0; c < C; ++c) {
      splat(rn[c], s[c]);
      tS[c * tc + tl] = rn[c];
    }
    serial_back(s, tl, tR, tN, tS, tc);
    hermite(BT, tl, tH, tSl, tc, tS, tc, true, false);
  }

  // Verify each block's guess at its end against the true next slope, right to left; a
  // block that differs is recomputed serially from its start state and the true value.
  Real next[C];
  for (std::size_t c = 0; c < C; ++c) next[c] = tS[c * tc];  // s_BT
  for (std::size_t q = Q; q-- > 0;) {
    bool match = true;
    for (std::size_t c = 0; c < C && match; ++c) match = same_bits(gq[q * C + c], next[c]);
    if (!match) {
      const std::size_t B0 = 1 + q * PK;
      natural(B0);
      V r, rp[C], s[C];
      M bm{};
      splat(fsR[q], r);
      for (std::size_t c = 0; c < C; ++c) splat(fsN[q * C + c], rp[c]);
      serial_fwd(r, rp, PK, hN + W + 1, rhN + W + 1, Lp, tR, tN, bm);
      for (std::size_t c = 0; c < C; ++c) {
        splat(next[c], s[c]);
        sN[c * (PK + 1) + PK] = next[c];
      }
      serial_back(s, PK, tR, tN, sN, PK + 1);
      hermite(B0, PK, hN + W + 1, slN + W + 1, Lp, sN, PK + 1, false, false);
      for (std::size_t c = 0; c < C; ++c) vq[q * C + c] = sN[c * (PK + 1)];
    }
    for (std::size_t c = 0; c < C; ++c) next[c] = vq[q * C + c];
  }
  // Segment 0 (row 0's slope from s_1).
  {
    const Real h0 = x[1] - x[0];
    Real sl0[C], s01[2 * C];
    V rr;
    splat(ratio0, rr);
    for (std::size_t c = 0; c < C; ++c) {
      sl0[c] = (y[C + c] - y[c]) / h0;
      V nn, s;
      splat(rn0[c], nn);
      splat(next[c], s);
      back(rr, nn, s);
      s01[2 * c] = s[0];
      s01[2 * c + 1] = next[c];
    }
    hermite(0, 1, &h0, sl0, 1, s01, 2, false, false);
  }
  if (stream) stream_fence();
  return true;
}
#endif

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
/// 1..3 columns) run rows 1..n and the back substitution in cubic_spline_lanes instead,
/// with the same results bit for bit.
template <std::size_t C, scalar Real, class Validate>
[[nodiscard]] ppoly<Real> cubic_spline_stream(std::span<const Real> x, uninit_vector<Real> owned_x,
                                              std::span<const Real> y, std::size_t columns,
                                              const cubic_end<Real>& lo, const cubic_end<Real>& hi,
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
    // Long inputs: the lanes (bit for bit these rows; see cubic_spline_lanes).
    if constexpr (C > 0 && (std::is_same_v<Real, double> || std::is_same_v<Real, float>)) {
      const cubic_lane_tuning& kn = cubic_lane_knobs;
      const std::size_t lk = (std::max<std::size_t>(kn.lane_rows, 1) + 7) / 8 * 8;
      if (!parabola && m >= kn.min_points && n > 1 + std::min(kn.back_warmup, lk) + 8 * lk) {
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
        if (cubic_spline_lanes<C>(x, y, ratio0, rn0.data(), coef, copy_x ? &owned_x : nullptr, ok,
                                  lbad, tail_row)) {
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
#if defined(__GNUC__) || defined(__clang__)
        // Ask for the storage two buffers ahead now (reserved: the addresses are the
        // vector's), so that the next flushes find their lines on the way: W3 forward sweep
        // 9.2 -> 7.7 ms when memory is contended, no change when it is not.
        const std::size_t ahead = std::min(coef.capacity(), coef.size() + 2 * rows * seg);
        constexpr std::size_t line = sizeof(Real) < 64 ? 64 / sizeof(Real) : 1;
        for (std::size_t q = ahead > rows * seg ? ahead - rows * seg : 0; q < ahead; q += line)
          __builtin_prefetch(coef.data() + q, 1);
#endif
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
  // (W3, back substitution: 4.8 ms with 64 segments, 2.8 ms with 32, 3.3 ms with 16).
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
                                            const cubic_end<Real>& right) {
  using kind = cubic_end_kind;
  const std::size_t cols = columns;
  const bool periodic = left.kind == kind::periodic || right.kind == kind::periodic;
  // The non-periodic construction checks x and y as it reads them (cubic_spline_stream);
  // what it cannot see is checked here, and every failure first runs the checks in their
  // documented order, so that the error reported is always the first of them.
  auto validate = [&] { detail::require_function_data(x, y, cols, 2, "cubic_spline"); };
  if (periodic || cols == 0 || x.size() < 2 || y.size() != x.size() * cols) validate();
  try {
    detail::require_end_value(left, cols, "left");
    detail::require_end_value(right, cols, "right");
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
            detail::cat("cubic_spline: periodic ends need the first and last "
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
    switch (cols) {
      case 1:
        return detail::cubic_spline_stream<1>(x, std::move(owned_x), y, cols, lo, hi, validate);
      case 2:
        return detail::cubic_spline_stream<2>(x, std::move(owned_x), y, cols, lo, hi, validate);
      case 3:
        return detail::cubic_spline_stream<3>(x, std::move(owned_x), y, cols, lo, hi, validate);
      default:
        return detail::cubic_spline_stream<0>(x, std::move(owned_x), y, cols, lo, hi, validate);
    }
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
    detail::solve_cyclic_tridiagonal(std::move(lower), std::move(diag), std::move(upper),
                                     std::span<Real>(s.data(), n * cols), cols);
  }
  for (std::size_t c = 0; c < cols; ++c) s[n * cols + c] = s[c];
  if (owned_x.empty())
    return detail::hermite_ppoly(x, y, std::span<const Real>(s), cols, "cubic_spline");
  return detail::hermite_ppoly(std::move(owned_x), y, std::span<const Real>(s), cols,
                               "cubic_spline");
}

}  // namespace detail

/// The C2 cubic spline through (x_i, y_i), i = 0..n, with the given end conditions.
///
/// Guarantees: interpolates every node (to rounding; exactly for exact Real); C2 on the whole
/// domain (periodic: also where it closes); reproduces cubic data with not-a-knot ends or with
/// the data's own end derivatives, and linear data with natural ends. Columns are independent.
/// Like SciPy's CubicSpline: with 2 points, not-a-knot and periodic ends become the chord's
/// slope (a line; a constant for periodic); with 3 points and not-a-knot at both ends, the
/// parabola through them.
/// Complexity: O(n columns) time and memory; one tridiagonal factorization for all columns.
/// @param x        abscissas: finite, strictly increasing, at least 2 values
/// @param y        ordinates, point-major (y[i * columns + c]): finite, x.size() * columns values
/// @param columns  number of y columns (>= 1)
/// @param left, right  end conditions (default not-a-knot, as SciPy); derivative values: none or
///                 one finite value per column; periodic must be at both ends, with y_0 == y_n
/// @throws invalid_input  a rule above is broken; the message names the argument and index
/// @throws numerical_error  a pivot of the slope system vanishes (not for valid input)
///
///     const std::vector<double> x{0, 1, 3, 4}, y{0, 2, 1, 3};
///     auto s = splinekit::cubic_spline<double>(x, y, 1, splinekit::cubic_end<double>::natural(),
///                                              splinekit::cubic_end<double>::natural());
///     double v = s(2.0)[0], slope = s.derivative(2.0)[0];
///
/// Reference: de Boor, "A Practical Guide to Splines", ch. IV; SciPy's CubicSpline.
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline(std::span<const Real> x, std::span<const Real> y,
                                       std::size_t columns = 1, const cubic_end<Real>& left = {},
                                       const cubic_end<Real>& right = {}) {
  return detail::cubic_spline_impl(x, detail::uninit_vector<Real>{}, y, columns, left, right);
}

/// cubic_spline for std::vector arguments (so that Real is deduced).
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline(const std::vector<Real>& x, const std::vector<Real>& y,
                                       std::size_t columns = 1, const cubic_end<Real>& left = {},
                                       const cubic_end<Real>& right = {}) {
  return cubic_spline(std::span<const Real>(x), std::span<const Real>(y), columns, left, right);
}

/// The scope text's natural cubic spline: cubic_spline with s'' = 0 at both ends.
template <scalar Real>
[[nodiscard]] ppoly<Real> natural_cubic_spline(std::span<const Real> x, std::span<const Real> y,
                                               std::size_t columns = 1) {
  return cubic_spline(x, y, columns, cubic_end<Real>::natural(), cubic_end<Real>::natural());
}
template <scalar Real>
[[nodiscard]] ppoly<Real> natural_cubic_spline(const std::vector<Real>& x,
                                               const std::vector<Real>& y,
                                               std::size_t columns = 1) {
  return natural_cubic_spline(std::span<const Real>(x), std::span<const Real>(y), columns);
}

/// The C2 cubic spline curve through points P_0..P_n in `dim` dimensions (flat, dim values
/// each), at parameters chosen by `kind` (curve_parameters: over [0, 1]).
///
/// Guarantees: passes through every point at its parameter; C2 in the parameter; affine
/// invariant for uniform parameters, invariant under rigid motions for chord-length and
/// centripetal ones. Periodic ends make a closed C2 loop (needs P_0 == P_n).
/// Complexity: O(n dim).
/// @param points  finite, at least 2 points; chord/centripetal: no two consecutive equal
/// @throws invalid_input  a rule above is broken (the message names the points' indices), or
///         the end conditions are invalid (see cubic_spline)
///
///     const std::vector<double> p{0, 0, 1, 1, 2, 0};  // three 2-D points
///     auto c = splinekit::cubic_spline_curve<double>(p, 2,
///         splinekit::parameterization::centripetal);
///
/// Reference: Lee, "Choosing nodes in parametric curve interpolation", CAD 21 (1989).
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve(std::span<const Real> points, std::size_t dim,
                                             parameterization kind,
                                             const cubic_end<Real>& left = {},
                                             const cubic_end<Real>& right = {}) {
  auto t = curve_parameters(points, dim, kind);
  const std::span<const Real> tv(t);  // the result's breakpoints: a copy in its own storage
  return detail::cubic_spline_impl(tv, detail::uninit_vector<Real>(t.begin(), t.end()), points, dim,
                                   left, right);
}
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve(const std::vector<Real>& points, std::size_t dim,
                                             parameterization kind,
                                             const cubic_end<Real>& left = {},
                                             const cubic_end<Real>& right = {}) {
  return cubic_spline_curve(std::span<const Real>(points), dim, kind, left, right);
}

/// cubic_spline_curve for a range of point_like points (std::array<Real, N> or a user type).
template <point_range R,
          class Real = typename point_traits<std::ranges::range_value_t<R>>::scalar_type>
requires scalar<Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve(const R& points, parameterization kind,
                                             const cubic_end<Real>& left = {},
                                             const cubic_end<Real>& right = {}) {
  const auto flat = detail::flatten<Real>(points);
  return cubic_spline_curve(std::span<const Real>(flat),
                            point_traits<std::ranges::range_value_t<R>>::dim, kind, left, right);
}

}  // namespace splinekit
