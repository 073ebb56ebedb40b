// SPDX-License-Identifier: MIT
#pragma once
// The lane construction of long cubic splines (serves detail/cubic_spline.hpp): Thomas'
// serial chains split across the 8 lanes of a vector, each lane started early from a guessed
// state and verified bit for bit. The one file of the cubic spline that uses the GCC/Clang
// vector extensions; other compilers build without it (SPLINEKIT_CUBIC_LANES undefined) and
// run the serial sweep, with the same results. The construction runs at the dispatcher's
// level (detail/dispatch.hpp): an 8-lane vector is one AVX-512 register at v4, two AVX2
// registers at v3, four SSE2 registers at the baseline. Not API.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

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

/// Knobs of the lane construction (not part of the API: cubic_spline passes the defaults,
/// tests pass smaller values to force every recomputation path).
struct cubic_lane_tuning {
  std::size_t lane_rows = 512;    ///< K: rows per lane and block (a block has 8 K rows)
  std::size_t warmup = 48;        ///< rows a lane's forward chain starts before its first row
  std::size_t back_warmup = 48;   ///< rows a lane's back substitution starts past its last (<= K)
  std::size_t min_points = 4096;  ///< fewer points: the serial sweep
  /// Coefficient arrays of at least this many bytes are written with streaming stores (they
  /// would not stay in the caches anyway); smaller ones stay in the caches for their first use.
  std::size_t stream_bytes = std::size_t(4) << 20;
};

/// True when these knobs send m points (n = m - 1 segments) to the lanes: enough points, and
/// more rows than one block and its back warmup.
[[nodiscard]] inline bool cubic_lanes_apply(const cubic_lane_tuning& kn, std::size_t m) noexcept {
  const std::size_t lk = (std::max<std::size_t>(kn.lane_rows, 1) + 7) / 8 * 8;
  return m >= kn.min_points && m - 1 > 1 + std::min(kn.back_warmup, lk) + 8 * lk;
}

#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)
#define SPLINEKIT_CUBIC_LANES 1
#if !defined(__clang__)
// GCC 12 reports the lanes' vectors as maybe uninitialized where splat() writes them (even
// value-initialized ones), in the dispatched wrappers (flatten + optimize): a false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
/// The lanes' vector types: 8 values (GCC and Clang vector extensions). Their alignment
/// follows the translation unit's flags (16 bytes at the baseline), while the dispatched
/// wrappers' code assumes their registers' (64 at v4): the lane buffer is aligned by hand.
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
/// forward chains run.
///
///     cubic_lanes<C, Real> lanes(x, y, coef, xcopy, tuning, ok, bad);
///     if (lanes.run(ratio0, rn0, last_row)) ...  // else: the serial sweep
template <std::size_t C, class Real>
class cubic_lanes {
 public:
  /// `ok` is and-ed with the finiteness and order checks of x and y; `bad` or-ed with the
  /// flag of a coefficient the by-products Hermite step cannot give (the caller then reruns
  /// the serial sweep, which divides).
  cubic_lanes(std::span<const Real> x_in, std::span<const Real> y_in, uninit_vector<Real>& coef_in,
              uninit_vector<Real>* xcopy_in, const cubic_lane_tuning& kn, bool& ok_in,
              unsigned& bad_in)
      : x_(x_in),
        y_(y_in),
        coef_(coef_in),
        xcopy_(xcopy_in),
        ok_(ok_in),
        bad_(bad_in),
        n_(x_in.size() - 1),
        K_(up8(std::max<std::size_t>(kn.lane_rows, 1))),
        W_(kn.warmup),
        WB_(std::min(kn.back_warmup, K_)),
        PK_(P * K_),
        Q_((n_ - 1 - WB_) / PK_),
        L_(W_ + 1 + PK_ + WB_),
        Lp_(L_ + 8),
        J_(W_ + K_),
        Jp_(up8(J_ + 1)),
        tc_(PK_ + WB_ + 2),
        nat_(Lp_ * (1 + 2 * C) + (PK_ + 1) * C + (1 + C) * WB_),
        lane_(Jp_ * (1 + C) + (J_ + 1) * (1 + C) + K_ * C + 1),  // + 1: room to align
        tail_(tc_ * (2 + 3 * C)),
        blocks_(Q_ * (1 + 3 * C)),
        stream_(can_stream<Real>() && n_ * seg * sizeof(Real) >= kn.stream_bytes),
        pend_(stream_ ? PK_ * seg : 0),
        line_off_((reinterpret_cast<std::uintptr_t>(coef_in.data()) / sizeof(Real)) % per_line),
        drain_step_((PK_ * seg + W_ + K_ - 1) / (W_ + K_)) {}

  /// Runs the construction from row 0's state (`ratio0`, `rn0`); `last_row(prev_ratio, rp,
  /// sc, dxp, rn)` runs row n (the end condition) as the serial code does. Returns false,
  /// with nothing to keep, when a pivot of rows 1..n-1 fails: the caller then runs the
  /// serial sweep, which reports it.
  template <class LastRow>
  [[nodiscard]] bool run(const Real& ratio0, const Real* rn0, LastRow&& last_row) {
#if defined(SPLINEKIT_DISPATCH)
    switch (active_isa()) {
      case isa::v4:
        return run_v4(ratio0, rn0, last_row);
      case isa::v3:
        return run_v3(ratio0, rn0, last_row);
      default:
        break;
    }
#endif
    return run_at<isa::baseline>(ratio0, rn0, last_row);
  }

 private:
#if defined(SPLINEKIT_DISPATCH)
  template <class LastRow>
  SPLINEKIT_KERNEL_V3 bool run_v3(const Real& ratio0, const Real* rn0, LastRow& last_row) {
    return run_at<isa::v3>(ratio0, rn0, last_row);
  }
  template <class LastRow>
  SPLINEKIT_KERNEL_V4 bool run_v4(const Real& ratio0, const Real* rn0, LastRow& last_row) {
    return run_at<isa::v4>(ratio0, rn0, last_row);
  }
#endif
  /// run, compiled for the caller's level; L selects the transposes' form (transpose).
  template <isa L, class LastRow>
  bool run_at(const Real& ratio0, const Real* rn0, LastRow& last_row) {
    if (xcopy_) xcopy_->push_back(x_[0]);
    coef_.resize(n_ * seg);  // no fill (uninit_vector): every value is written below
    tr_ = ratio0;
    for (std::size_t c = 0; c < C; ++c) tn_[c] = rn0[c];
    for (std::size_t q = 0; q < Q_; ++q) {
      const std::size_t B0 = 1 + q * PK_;
      fsR_[q] = tr_;
      for (std::size_t c = 0; c < C; ++c) fsN_[q * C + c] = tn_[c];
      natural(B0);
      if (!forward_block<L>(q, B0)) return false;
      rows_past_block();
      back_block<L>(q);
      drain(PK_ * seg);  // the previous block's rest, before `pend` takes this one
      hermite(B0, PK_, hN_ + W_ + 1, slN_ + W_ + 1, Lp_, sN_, PK_ + 1, true, stream_);
    }
    drain(PK_ * seg);
    if (!run_tail(last_row)) return false;
    repair_blocks();
    first_segment(ratio0, rn0);
    if (stream_) stream_fence();
    return true;
  }

  static constexpr std::size_t P = 8, seg = 4 * C;
  using V = cubic_lanes_vec<Real>;
  using M = decltype(V{} > V{});
  static constexpr std::size_t per_line = 64 / sizeof(Real);
  [[nodiscard]] static constexpr std::size_t up8(std::size_t v) { return (v + 7) / 8 * 8; }
  /// The first address in p[0, 2) aligned to sizeof(V) (p is aligned to alignof(V), which
  /// divides sizeof(V)).
  [[nodiscard]] static V* aligned_lanes(V* p) noexcept {
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p), s = sizeof(V);
    return a % s == 0 ? p : reinterpret_cast<V*>(reinterpret_cast<char*>(p) + (s - a % s));
  }

  static void splat(const Real& s, V& v) { v = V{s, s, s, s, s, s, s, s}; }
  /// One forward row in every lane (the serial sweep's thomas_row and right-hand sides):
  /// lower lo, upper up, right-hand sides rh; state r (ratio) and rp; failing pivots into bm.
  /// L: the pivot test's form (pivot_test); the values are the same at every level.
  template <isa L = isa::baseline>
  static void fwd(const V& lo, const V& up, const V* rh, V& r, V* rp, M& bm) {
    const Real tiny = Real(4) * std::numeric_limits<Real>::epsilon();
    const M absm = ~(M)(-V{});  // all bits but the sign
    // 2 (up + lo) as a sum, the same value: no second product that a multiply-add could
    // absorb instead of lo * r, so that every copy of this code contracts alike.
    const V sum = up + lo, diag = sum + sum;
    V piv = diag;
    piv -= lo * r;
    const V scale = (V)((M)diag & absm) + (V)((M)lo & absm) + (V)((M)up & absm);
    pivot_test<L>((V)((M)piv & absm), tiny * scale, bm);
    r = up / piv;
    for (std::size_t c = 0; c < C; ++c) {
      V v = rh[c];
      v -= lo * rp[c];
      rp[c] = v / piv;
    }
  }
  /// bm |= ~(a > b), lane by lane. At v3 in double GCC 12 lowers the 8-wide comparison
  /// element by element (vcomisd and a conditional move per lane, through the stack: the
  /// hottest code of W3 build at v3); there it runs as two 4-wide comparisons. The same mask.
  template <isa L>
  static void pivot_test(const V& a, const V& b, M& bm) {
    if constexpr (L == isa::v3 && std::is_same_v<Real, double>) {
      typedef Real H __attribute__((vector_size(4 * sizeof(Real))));
      const H a0 = __builtin_shufflevector(a, a, 0, 1, 2, 3);
      const H a1 = __builtin_shufflevector(a, a, 4, 5, 6, 7);
      const H b0 = __builtin_shufflevector(b, b, 0, 1, 2, 3);
      const H b1 = __builtin_shufflevector(b, b, 4, 5, 6, 7);
      const auto m0 = a0 > b0, m1 = a1 > b1;
      bm |= ~(M)__builtin_shufflevector(m0, m1, 0, 1, 2, 3, 4, 5, 6, 7);
    } else {
      bm |= ~(a > b);
    }
  }
  /// One back-substitution row: s = nn - rr s.
  static void back(const V& rr, const V& nn, V& s) { s = nn - rr * s; }

  /// 8 x 8 transpose in place: r[i][k] -> r[k][i]. Moves only, so every form gives the
  /// same bits. At v3 in double (two AVX2 registers per vector) GCC 12 lowers the 8-wide
  /// two-source shuffles below through the stack, element by element (a third of W3 build's
  /// time at v3 went there): there the transpose runs on the 4-wide halves, four 4 x 4
  /// transposes of in-register shuffles (transpose_halves).
  template <isa L>
  static void transpose(V* r) {
    if constexpr (L == isa::v3 && std::is_same_v<Real, double>) {
      transpose_halves(r);
      return;
    }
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
  }
  /// transpose by 4-wide halves (double): row i = (a_i, b_i); the result's row k < 4 is
  /// (column k of a_0..a_3, of a_4..a_7), row k + 4 likewise of the b halves.
  static void transpose_halves(V* r) {
    typedef Real H __attribute__((vector_size(4 * sizeof(Real))));
    H a[8], b[8];
    for (std::size_t i = 0; i < 8; ++i) {
      a[i] = __builtin_shufflevector(r[i], r[i], 0, 1, 2, 3);
      b[i] = __builtin_shufflevector(r[i], r[i], 4, 5, 6, 7);
    }
    // x[0..4) -> y: y[k][i] = x[i][k]
    auto t4 = [](const H* x, H* y) {
      const H t0 = __builtin_shufflevector(x[0], x[1], 0, 4, 2, 6);
      const H t1 = __builtin_shufflevector(x[0], x[1], 1, 5, 3, 7);
      const H t2 = __builtin_shufflevector(x[2], x[3], 0, 4, 2, 6);
      const H t3 = __builtin_shufflevector(x[2], x[3], 1, 5, 3, 7);
      y[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
      y[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
      y[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
      y[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
    };
    H ta[4], tb[4], tc[4], td[4];
    t4(a, ta);
    t4(a + 4, tb);
    t4(b, tc);
    t4(b + 4, td);
    for (std::size_t k = 0; k < 4; ++k) {
      r[k] = __builtin_shufflevector(ta[k], tb[k], 0, 1, 2, 3, 4, 5, 6, 7);
      r[k + 4] = __builtin_shufflevector(tc[k], td[k], 0, 1, 2, 3, 4, 5, 6, 7);
    }
  }
  /// Lane layout: dst[j][p] = src[p * K + j], j < cnt (rounded up to 8; src has room).
  template <isa L>
  void to_lanes(const Real* src, V* dst, std::size_t cnt) const {
    for (std::size_t j0 = 0; j0 < cnt; j0 += 8) {
      V r[8];
      for (std::size_t p = 0; p < P; ++p) std::memcpy(&r[p], src + p * K_ + j0, sizeof(V));
      transpose<L>(r);
      for (std::size_t k = 0; k < 8; ++k) dst[j0 + k] = r[k];
    }
  }

  /// Natural-order inputs of rows B0 - W - 1 .. B0 + PK + WB - 1 (rows before 0: stand-ins).
  void natural(std::size_t B0) {
    const Real three(3);
    const std::ptrdiff_t r0 = static_cast<std::ptrdiff_t>(B0) - static_cast<std::ptrdiff_t>(W_) - 1;
    std::size_t t0 = 0;
    for (; r0 + static_cast<std::ptrdiff_t>(t0) < 0; ++t0) {
      hN_[t0] = Real(1);
      for (std::size_t c = 0; c < C; ++c) slN_[c * Lp_ + t0] = rhN_[c * Lp_ + t0] = Real(0);
    }
    const std::size_t b = static_cast<std::size_t>(r0 + static_cast<std::ptrdiff_t>(t0));
    const Real* xb = x_.data() + b;
    const Real* yb = y_.data() + b * C;
    const std::size_t cnt = L_ - t0;
    unsigned good = 1;
    Real* h = hN_ + t0;
    for (std::size_t t = 0; t < cnt; ++t) {
      h[t] = xb[t + 1] - xb[t];
      good &= static_cast<unsigned>(h[t] > Real(0));
    }
    for (std::size_t c = 0; c < C; ++c) {
      Real* sl = slN_ + c * Lp_ + t0;
      for (std::size_t t = 0; t < cnt; ++t) {
        const Real y1 = yb[(t + 1) * C + c];
        good &= static_cast<unsigned>(finite_value(y1));
        sl[t] = (y1 - yb[t * C + c]) / h[t];
      }
    }
    std::size_t t1 = std::max<std::size_t>(t0, 1);
    if (b == 0) {  // row 0: its right-hand side is the end condition's, not used here
      for (std::size_t c = 0; c < C; ++c) rhN_[c * Lp_ + t0] = Real(0);
      t1 = std::max(t1, t0 + 1);
    }
    for (std::size_t c = 0; c < C; ++c) {
      const Real* sl = slN_ + c * Lp_;
      Real* rh = rhN_ + c * Lp_;
      for (std::size_t t = t1; t < L_; ++t)
        rh[t] = three * (hN_[t] * sl[t - 1] + hN_[t - 1] * sl[t]);
    }
    ok_ = ok_ && good != 0;
  }

  /// Streams at least `values` more pending values (up to a line boundary of coef), or the
  /// rest. Long coefficient arrays are written with streaming stores (no read of the lines
  /// first), and not in one burst after each block: a block's coefficients go to `pend` (in
  /// L2), and the next block's forward chains, bound by their divisions while the memory
  /// idles, stream them out a few lines a step. Coefficients of the tail and of the
  /// verification's recomputations, written after everything pending, go to `coef` directly.
  void drain(std::size_t values) {
    if (pend_at_ >= pend_end_) return;
    const std::size_t want = (pend_at_ + values + line_off_ + per_line - 1) / per_line * per_line;
    const std::size_t e = std::min(pend_end_, want - line_off_);
    stream_copy(coef_.data() + pend_at_, pend_.data() + (pend_at_ - pend_base_), e - pend_at_);
    pend_at_ = e;
  }

  /// Hermite coefficients of segments B0 .. B0 + cnt - 1 from h[u], slopes sl[c * ls + u]
  /// and s[c * ss + u] (u <= cnt), into `coef` (sized at the start, not filled), or, with
  /// `to_pend`, into `pend` for streaming; with `append`, the breakpoints go to `xcopy`.
  void hermite(std::size_t B0, std::size_t cnt, const Real* h, const Real* sl, std::size_t ls,
               const Real* s, std::size_t ss, bool append, bool to_pend) {
    unsigned nf = 0;
    const Real* const yb = y_.data() + B0 * C;
    if (append && xcopy_)
      xcopy_->insert(xcopy_->end(), x_.begin() + static_cast<std::ptrdiff_t>(B0),
                     x_.begin() + static_cast<std::ptrdiff_t>(B0 + cnt));
    if (to_pend) {
      pend_base_ = pend_at_ = B0 * seg;
      pend_end_ = (B0 + cnt) * seg;
    }
    Real* const a = to_pend ? pend_.data() : coef_.data() + B0 * seg;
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
    bad_ |= nf;
  }

  /// Serial forward rows (broadcast: the lanes' code) from state (r, rp) over `cnt` rows with
  /// lower h[u], upper h[u - 1], right-hand sides rh[c * ls + u]; results into R[u], N[u C + c].
  static void serial_fwd(V& r, V* rp, std::size_t cnt, const Real* h, const Real* rh,
                         std::size_t ls, Real* R, Real* N, M& bm) {
    for (std::size_t u = 0; u < cnt; ++u) {
      V lo{}, up{}, rv[C]{};
      splat(h[u], lo);
      splat(h[static_cast<std::ptrdiff_t>(u) - 1], up);
      for (std::size_t c = 0; c < C; ++c) splat(rh[c * ls + u], rv[c]);
      fwd(lo, up, rv, r, rp, bm);
      R[u] = r[0];
      for (std::size_t c = 0; c < C; ++c) N[u * C + c] = rp[c][0];
    }
  }
  /// Serial back substitution from s over `cnt` rows: S[c * ss + u].
  static void serial_back(V* s, std::size_t cnt, const Real* R, const Real* N, Real* S,
                          std::size_t ss) {
    for (std::size_t u = cnt; u-- > 0;) {
      V rr{};
      splat(R[u], rr);
      for (std::size_t c = 0; c < C; ++c) {
        V nn{};
        splat(N[u * C + c], nn);
        back(rr, nn, s[c]);
        S[c * ss + u] = s[c][0];
      }
    }
  }

  /// Where the forward steps of a block stand in their prefetches: while the chains run (they
  /// leave the memory idle) they ask for the lines this block writes (reserved storage) and
  /// the next block reads, a few a step: 4 of `coef`, 1 of `xcopy`, of x and, C, of y (enough
  /// for J >= K steps); with streaming stores, a few lines of the previous block's
  /// coefficients go out instead of the `coef` prefetches.
  struct block_prefetch {
    const char* pc;
    const char* pw;
    const char* px;
    const char* py;
    std::size_t ec, ew, ex, ey;
    std::size_t oc = 0, ow = 0, ox = 0, oy = 0;
  };
  [[nodiscard]] block_prefetch prefetch_plan(std::size_t B0) const {
    const std::size_t nx = std::min(n_ + 1, B0 + PK_),
                      nb = std::min(n_ + 1, nx + PK_ + WB_ + 1) - nx;
    return {reinterpret_cast<const char*>(coef_.data() + B0 * seg),
            xcopy_ ? reinterpret_cast<const char*>(xcopy_->data() + B0) : nullptr,
            reinterpret_cast<const char*>(x_.data() + nx),
            reinterpret_cast<const char*>(y_.data() + nx * C),
            PK_ * seg * sizeof(Real),
            xcopy_ ? PK_ * sizeof(Real) : 0,
            nb * sizeof(Real),
            nb * C * sizeof(Real)};
  }
  void prefetch_step(block_prefetch& f) {
    if (stream_)
      drain(drain_step_);
    else
      for (std::size_t k = 0; k < 4; ++k, f.oc += 64)
        if (f.oc < f.ec) prefetch_write(f.pc + f.oc);
    if (f.ow < f.ew) prefetch_write(f.pw + f.ow);
    if (f.ox < f.ex) prefetch_read(f.px + f.ox);
    for (std::size_t c = 0; c < C; ++c, f.oy += 64)
      if (f.oy < f.ey) prefetch_read(f.py + f.oy);
    f.ow += 64;
    f.ox += 64;
  }
  /// Forward steps j0 .. j1 - 1 of every lane from state (r, rp); the warmup's and the
  /// lanes' rows run this same code, so that they round (and contract multiply-adds) alike.
  template <isa L>
  void forward_steps(std::size_t j0, std::size_t j1, V& r, V* rp, M& bm, block_prefetch& f) {
    for (std::size_t j = j0; j < j1; ++j) {
      prefetch_step(f);
      V rh[C];
      for (std::size_t c = 0; c < C; ++c) rh[c] = LB_[c * Jp_ + j];
      fwd<L>(LH_[j + 1], LH_[j], rh, r, rp, bm);
      LR_[j + 1] = r;
      for (std::size_t c = 0; c < C; ++c) LN_[c * (J_ + 1) + j + 1] = rp[c];
    }
  }

  /// The forward chains of block q (first row B0) in the lanes, each verified against the
  /// true state (tr, tn) and recomputed when it differs; leaves the state after the block in
  /// (tr, tn). False when a pivot fails.
  template <isa L>
  [[nodiscard]] bool forward_block(std::size_t q, std::size_t B0) {
    // Lane layout: lane p's step j is row B0 + p K - W + j (natural index p K + j + 1).
    to_lanes<L>(hN_, LH_, J_ + 1);
    for (std::size_t c = 0; c < C; ++c) to_lanes<L>(rhN_ + c * Lp_ + 1, LB_ + c * Jp_, J_);
    V r{}, rp[C]{};
    M bm{};
    LR_[0] = r;
    for (std::size_t c = 0; c < C; ++c) LN_[c * (J_ + 1)] = rp[c];
    block_prefetch f = prefetch_plan(B0);
    forward_steps<L>(0, W_, r, rp, bm, f);
    bm = M{};  // the warmup's pivots do not count
    forward_steps<L>(W_, J_, r, rp, bm, f);
    // Verify lane by lane against the true state; recompute a lane that differs.
    for (std::size_t p = 0; p < P; ++p) {
      bool match = !(q == 0 && p == 0 && W_ > 0) && same_bits(Real(LR_[W_][p]), tr_);
      for (std::size_t c = 0; c < C && match; ++c)
        match = same_bits(Real(LN_[c * (J_ + 1) + W_][p]), tn_[c]);
      bool pivot_bad = bm[p] != 0;
      if (!match) {
        V r1{}, rp1[C]{};
        M bm1{};
        splat(tr_, r1);
        for (std::size_t c = 0; c < C; ++c) splat(tn_[c], rp1[c]);
        for (std::size_t j = W_; j < J_; ++j) {
          V lo{}, up{}, rh[C]{};
          splat(LH_[j + 1][p], lo);
          splat(LH_[j][p], up);
          for (std::size_t c = 0; c < C; ++c) splat(LB_[c * Jp_ + j][p], rh[c]);
          fwd(lo, up, rh, r1, rp1, bm1);
          LR_[j + 1][p] = r1[0];
          for (std::size_t c = 0; c < C; ++c) LN_[c * (J_ + 1) + j + 1][p] = rp1[c][0];
        }
        pivot_bad = bm1[0] != 0;
      }
      if (pivot_bad) return false;
      tr_ = LR_[J_][p];
      for (std::size_t c = 0; c < C; ++c) tn_[c] = LN_[c * (J_ + 1) + J_][p];
    }
    return true;
  }

  /// The forward rows past the block, for the last lane's back warmup.
  void rows_past_block() {
    V r{}, rp[C]{};
    M bm{};
    splat(tr_, r);
    for (std::size_t c = 0; c < C; ++c) splat(tn_[c], rp[c]);
    serial_fwd(r, rp, WB_, hN_ + W_ + 1 + PK_, rhN_ + W_ + 1 + PK_, Lp_, lookR_, lookN_, bm);
  }

  /// Back substitution of block q in the lanes, each from a guess WB rows past its last row,
  /// each lane's start checked against the next lane's first value (recomputed when it
  /// differs); the block's slopes into sN (natural order), its guess at its end into gq, its
  /// first slope into vq.
  template <isa L>
  void back_block(std::size_t q) {
    V s[C]{}, g[C]{};
    for (std::size_t t = WB_; t-- > 0;) {
      V lr{}, rr{};
      splat(lookR_[t], lr);
      rr = __builtin_shufflevector(LR_[W_ + t + 1], lr, 1, 2, 3, 4, 5, 6, 7, 8);
      for (std::size_t c = 0; c < C; ++c) {
        V ln{}, nn{};
        splat(lookN_[t * C + c], ln);
        nn = __builtin_shufflevector(LN_[c * (J_ + 1) + W_ + t + 1], ln, 1, 2, 3, 4, 5, 6, 7, 8);
        back(rr, nn, s[c]);
      }
    }
    for (std::size_t c = 0; c < C; ++c) g[c] = s[c];
    for (std::size_t j = J_; j-- > W_;)
      for (std::size_t c = 0; c < C; ++c) {
        back(LR_[j + 1], LN_[c * (J_ + 1) + j + 1], s[c]);
        LS_[c * K_ + (j - W_)] = s[c];
      }
    for (std::size_t p = P - 1; p-- > 0;) {
      bool match = true;
      for (std::size_t c = 0; c < C && match; ++c)
        match = same_bits(Real(g[c][p]), Real(LS_[c * K_][p + 1]));
      if (match) continue;
      V s1[C]{};
      for (std::size_t c = 0; c < C; ++c) {
        splat(LS_[c * K_][p + 1], s1[c]);
        g[c][p] = LS_[c * K_][p + 1];
      }
      for (std::size_t j = J_; j-- > W_;) {
        V rr{};
        splat(LR_[j + 1][p], rr);
        for (std::size_t c = 0; c < C; ++c) {
          V nn{};
          splat(LN_[c * (J_ + 1) + j + 1][p], nn);
          back(rr, nn, s1[c]);
          LS_[c * K_ + (j - W_)][p] = s1[c][0];
        }
      }
    }
    for (std::size_t c = 0; c < C; ++c) {
      gq_[q * C + c] = g[c][P - 1];
      vq_[q * C + c] = LS_[c * K_][0];
      Real* sc = sN_ + c * (PK_ + 1);
      for (std::size_t u0 = 0; u0 < K_; u0 += 8) {
        V r[8];
        for (std::size_t k = 0; k < 8; ++k) r[k] = LS_[c * K_ + u0 + k];
        transpose<L>(r);
        for (std::size_t p = 0; p < P; ++p) std::memcpy(sc + p * K_ + u0, &r[p], sizeof(V));
      }
      sc[PK_] = g[c][P - 1];
    }
  }

  /// The tail: rows BT .. n - 1 serially, row n (the end condition), back substitution from
  /// the exact s_n. False when a pivot fails.
  template <class LastRow>
  [[nodiscard]] bool run_tail(LastRow& last_row) {
    const Real three(3);
    const std::size_t BT = 1 + Q_ * PK_, tl = n_ - BT;
    unsigned good = 1;
    Real hp = x_[BT] - x_[BT - 1];
    Real slp[C];
    for (std::size_t c = 0; c < C; ++c) slp[c] = (y_[BT * C + c] - y_[(BT - 1) * C + c]) / hp;
    V r{}, rp[C]{};
    M bm{};
    splat(tr_, r);
    for (std::size_t c = 0; c < C; ++c) splat(tn_[c], rp[c]);
    for (std::size_t u = 0; u < tl; ++u) {
      const std::size_t i = BT + u;
      const Real hi = x_[i + 1] - x_[i];
      good &= static_cast<unsigned>(hi > Real(0));
      tH_[u] = hi;
      V lo{}, up{}, rh[C]{};
      for (std::size_t c = 0; c < C; ++c) {
        const Real y1 = y_[(i + 1) * C + c];
        good &= static_cast<unsigned>(finite_value(y1));
        const Real sl = (y1 - y_[i * C + c]) / hi;
        tSl_[c * tc_ + u] = sl;
        splat(three * (hi * slp[c] + hp * sl), rh[c]);
        slp[c] = sl;
      }
      splat(hi, lo);
      splat(hp, up);
      fwd(lo, up, rh, r, rp, bm);
      tR_[u] = r[0];
      for (std::size_t c = 0; c < C; ++c) tN_[u * C + c] = rp[c][0];
      hp = hi;
    }
    ok_ = ok_ && good != 0;
    if (bm[0] != 0) return false;
    Real rl[C], rn[C];
    for (std::size_t c = 0; c < C; ++c) rl[c] = rp[c][0];
    last_row(Real(r[0]), rl, slp, hp, rn);
    V s[C]{};
    for (std::size_t c = 0; c < C; ++c) {
      splat(rn[c], s[c]);
      tS_[c * tc_ + tl] = rn[c];
    }
    serial_back(s, tl, tR_, tN_, tS_, tc_);
    hermite(BT, tl, tH_, tSl_, tc_, tS_, tc_, true, false);
    return true;
  }

  /// Verifies each block's guess at its end against the true next slope, right to left; a
  /// block that differs is recomputed serially from its start state and the true value.
  /// Leaves s_1 in `next`.
  void repair_blocks() {
    for (std::size_t c = 0; c < C; ++c) next_[c] = tS_[c * tc_];  // s_BT
    for (std::size_t q = Q_; q-- > 0;) {
      bool match = true;
      for (std::size_t c = 0; c < C && match; ++c) match = same_bits(gq_[q * C + c], next_[c]);
      if (!match) {
        const std::size_t B0 = 1 + q * PK_;
        natural(B0);
        V r{}, rp[C]{}, s[C]{};
        M bm{};
        splat(fsR_[q], r);
        for (std::size_t c = 0; c < C; ++c) splat(fsN_[q * C + c], rp[c]);
        serial_fwd(r, rp, PK_, hN_ + W_ + 1, rhN_ + W_ + 1, Lp_, tR_, tN_, bm);
        for (std::size_t c = 0; c < C; ++c) {
          splat(next_[c], s[c]);
          sN_[c * (PK_ + 1) + PK_] = next_[c];
        }
        serial_back(s, PK_, tR_, tN_, sN_, PK_ + 1);
        hermite(B0, PK_, hN_ + W_ + 1, slN_ + W_ + 1, Lp_, sN_, PK_ + 1, false, false);
        for (std::size_t c = 0; c < C; ++c) vq_[q * C + c] = sN_[c * (PK_ + 1)];
      }
      for (std::size_t c = 0; c < C; ++c) next_[c] = vq_[q * C + c];
    }
  }

  /// Segment 0 (row 0's slope from s_1).
  void first_segment(const Real& ratio0, const Real* rn0) {
    const Real h0 = x_[1] - x_[0];
    Real sl0[C], s01[2 * C];
    V rr{};
    splat(ratio0, rr);
    for (std::size_t c = 0; c < C; ++c) {
      sl0[c] = (y_[C + c] - y_[c]) / h0;
      V nn{}, s{};
      splat(rn0[c], nn);
      splat(next_[c], s);
      back(rr, nn, s);
      s01[2 * c] = s[0];
      s01[2 * c + 1] = next_[c];
    }
    hermite(0, 1, &h0, sl0, 1, s01, 2, false, false);
  }

  // Inputs and results.
  std::span<const Real> x_, y_;
  uninit_vector<Real>& coef_;
  uninit_vector<Real>* xcopy_;
  bool& ok_;
  unsigned& bad_;
  // Sizes: n segments; K rows a lane, W and WB rows of forward and back warmup, PK rows a
  // block, Q full blocks (the caller makes n - 1 > WB + PK), L rows of a block's
  // natural-order inputs (Lp: with room for the transposes' last columns), J steps of a lane
  // (Jp rounded up to 8), tc the tail's capacity (>= its rows + 1, and >= PK).
  const std::size_t n_, K_, W_, WB_, PK_, Q_, L_, Lp_, J_, Jp_, tc_;
  // Buffers, allocated once: natural-order inputs of a block (column planes), lane layout,
  // the tail's rows, per block its start state (ratio, rn), its guess g and first slope v.
  std::vector<Real> nat_;
  std::vector<V> lane_;
  std::vector<Real> tail_;
  std::vector<Real> blocks_;
  Real* const hN_ = nat_.data();      // h of row B0 - W - 1 + t
  Real* const slN_ = hN_ + Lp_;       // [C][Lp]: chord slopes
  Real* const rhN_ = slN_ + Lp_ * C;  // [C][Lp]: right-hand sides
  Real* const sN_ = rhN_ + Lp_ * C;   // [C][PK + 1]: the block's slopes s, and the next's first
  Real* const lookR_ = sN_ + (PK_ + 1) * C;    // forward rows past the block (lane 7's back warmup)
  Real* const lookN_ = lookR_ + WB_;           // [t * C + c]
  V* const LH_ = aligned_lanes(lane_.data());  // [Jp]: h of the row before step j, then step j's
  V* const LB_ = LH_ + Jp_;                    // [C][Jp]: step j's right-hand side inputs
  V* const LR_ = LB_ + Jp_ * C;                // [J + 1]: ratio after step j - 1 (LR[0]: the guess)
  V* const LN_ = LR_ + (J_ + 1);               // [C][J + 1]: right-hand sides after step j - 1
  V* const LS_ = LN_ + (J_ + 1) * C;           // [C][K]: slopes of the lanes' rows
  Real* const tR_ = tail_.data();
  Real* const tH_ = tR_ + tc_;
  Real* const tN_ = tH_ + tc_;       // [u * C + c]
  Real* const tSl_ = tN_ + tc_ * C;  // [C][tc]
  Real* const tS_ = tSl_ + tc_ * C;  // [C][tc]
  Real* const fsR_ = blocks_.data();
  Real* const fsN_ = fsR_ + Q_;
  Real* const gq_ = fsN_ + Q_ * C;
  Real* const vq_ = gq_ + Q_ * C;
  // Streaming: coef[pend_at, pend_end) is still in `pend` (which holds coef[pend_base, ...)).
  const bool stream_;
  std::vector<Real> pend_;
  std::size_t pend_base_ = 0, pend_at_ = 0, pend_end_ = 0;
  const std::size_t line_off_;    // coef.data() is reserved: it does not move
  const std::size_t drain_step_;  // values streamed per forward step
  // The true forward state after the rows done so far; the true slope after a block.
  Real tr_{}, tn_[C]{};
  Real next_[C]{};
};
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
