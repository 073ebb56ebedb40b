// SPDX-License-Identifier: MIT
#pragma once
// The lane construction of long cubic splines (serves detail/cubic_spline.hpp): Thomas'
// serial chains split across the 8 lanes of a vector, each lane started early from a guessed
// state and verified bit for bit. The one file of the cubic spline that uses the GCC/Clang
// vector extensions; other compilers build without it (SPLINEKIT_CUBIC_LANES undefined) and
// run the serial sweep, with the same results. The construction runs at the dispatcher's
// level (detail/dispatch.hpp), each row of 8 lanes in pieces of the level's registers: one
// AVX-512 register at v4, two AVX2 registers at v3, four SSE2 (or NEON) registers at the
// baseline (double; float: 8 lanes in one register from AVX2 on). Not API.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/memory.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <utility>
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
/// The lanes' vectors: N values of Real (GCC and Clang vector extensions). The 8 lanes of a
/// block are computed in pieces of the widest register the level has (cubic_lanes' NP), never as
/// one 8-wide value that the level must emulate: GCC 12 keeps such a value (64 bytes of
/// double at v3, 32 or 64 bytes at the baseline) in memory and moves it element by element
/// through general registers at every copy, which made W3 build at v3 2.2x slower than at v4.
template <class Real, std::size_t N>
struct lane_vector {
  typedef Real type __attribute__((vector_size(N * sizeof(Real))));
  /// The same at any address of a Real: loads and stores of whole registers (a memcpy of 32
  /// bytes would be two 16-byte moves under GCC's generic tuning, and the register then read
  /// back whole stalls on the store forwarding).
  typedef Real unaligned __attribute__((vector_size(N * sizeof(Real)), aligned(alignof(Real))));
};
template <class Real, std::size_t N>
using lane_vector_t = typename lane_vector<Real, N>::type;

/// Bytes of the widest vector register of level L in this translation unit: the dispatched
/// levels' own, or for the baseline what the compiler's flags give (-march=native: the
/// native level; otherwise SSE2's, or NEON's, 16).
template <isa L>
[[nodiscard]] constexpr std::size_t lane_register_bytes() noexcept {
  if constexpr (L == isa::v4) {
    return 64;
  } else if constexpr (L == isa::v3) {
    return 32;
  } else {
#if defined(__AVX512F__)
    return 64;
#elif defined(__AVX__)
    return 32;
#else
    return 16;
#endif
  }
}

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
        stream_(can_stream<Real>() && n_ * seg * sizeof(Real) >= kn.stream_bytes),
        nat_n_(Lp_ * (1 + 2 * C) + (PK_ + 1) * C + (1 + C) * WB_),
        lane_n_((Jp_ * (1 + C) + (J_ + 1) * (1 + C) + K_ * C) * P + per_line),  // room to align
        tail_n_(tc_ * (2 + 3 * C)),
        blocks_n_(Q_ * (1 + 3 * C)),
        buf_(nat_n_ + lane_n_ + tail_n_ + blocks_n_ + (stream_ ? PK_ * seg : 0), true),
        line_off_((reinterpret_cast<std::uintptr_t>(coef_in.data()) / sizeof(Real)) % per_line),
        drain_step_((PK_ * seg + W_ + K_ - 1) / (W_ + K_)) {
    // Zeros, as value-initialized vectors were (the transposes move some unused values).
    std::fill_n(buf_.data(), nat_n_ + lane_n_ + tail_n_ + blocks_n_, Real(0));
  }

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
      rows_past_block<L>();
      back_block<L>(q);
      drain(PK_ * seg);  // the previous block's rest, before `pend` takes this one
      hermite<L>(B0, PK_, hN_ + W_ + 1, slN_ + W_ + 1, Lp_, sN_, PK_ + 1, true, stream_);
    }
    drain(PK_ * seg);
    if (!run_tail<L>(last_row)) return false;
    repair_blocks<L>();
    first_segment<L>(ratio0, rn0);
    if (stream_) stream_fence();
    return true;
  }

  static constexpr std::size_t P = 8, seg = 4 * C;
  static constexpr std::size_t per_line = 64 / sizeof(Real);
  [[nodiscard]] static constexpr std::size_t up8(std::size_t v) { return (v + 7) / 8 * 8; }
  /// The first 64-byte boundary in p[0, per_line).
  [[nodiscard]] static Real* aligned_rows(Real* p) noexcept {
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(p) % 64;
    return a == 0 ? p : p + (64 - a) / sizeof(Real);
  }
  /// Lanes per piece at level L (a piece: one register; G<L> = P / NP<L> pieces a row).
  template <isa L>
  static constexpr std::size_t NP = std::min<std::size_t>(P,
                                                          lane_register_bytes<L>() / sizeof(Real));
  template <isa L>
  static constexpr std::size_t G = P / NP<L>;
  template <isa L>
  using VP = lane_vector_t<Real, NP<L>>;
  template <class VT>
  using mask_of = decltype(VT{} > VT{});

  // (Vectors are passed and returned through references: a vector by value in a function
  // compiled for the baseline would change the ABI, -Wpsabi.)
  /// v = every element s (the sign of a zero kept).
  template <class VT, std::size_t... I>
  static void splat_n(const Real& s, VT& v, std::index_sequence<I...>) {
    v = VT{((void)I, s)...};
  }
  template <class VT>
  static void splat(const Real& s, VT& v) {
    splat_n(s, v, std::make_index_sequence<sizeof(VT) / sizeof(Real)>{});
  }
  template <class VT>
  using unaligned_of = typename lane_vector<Real, sizeof(VT) / sizeof(Real)>::unaligned;
  template <class VT>
  static void load(const Real* p, VT& v) {
    v = *reinterpret_cast<const unaligned_of<VT>*>(p);
  }
  template <class VT>
  static void store(Real* p, const VT& v) {
    *reinterpret_cast<unaligned_of<VT>*>(p) = v;
  }
  /// v = (a_1, ..., a_{N-1}, b_0): the elements one lane on, the next piece's first coming in.
  template <class VT, std::size_t... I>
  static void shift_in_n(const VT& a, const VT& b, VT& v, std::index_sequence<I...>) {
    v = __builtin_shufflevector(a, b, (I + 1)...);
  }
  template <class VT>
  static void shift_in(const VT& a, const VT& b, VT& v) {
    shift_in_n(a, b, v, std::make_index_sequence<sizeof(VT) / sizeof(Real)>{});
  }

  /// One forward row in every lane of a piece (the serial sweep's thomas_row and right-hand
  /// sides): lower lo, upper up, right-hand sides rh; state r (ratio) and rp; failing pivots
  /// into bm. Every lane, recomputation and broadcast row runs this code, on the pieces of
  /// its level: the same operations on the same values, so the same bits.
  template <class VT, class MT>
  static void fwd(const VT& lo, const VT& up, const VT* rh, VT& r, VT* rp, MT& bm) {
    const Real tiny = Real(4) * std::numeric_limits<Real>::epsilon();
    const MT absm = ~(MT)(-VT{});  // all bits but the sign
    // 2 (up + lo) as a sum, the same value: no second product that a multiply-add could
    // absorb instead of lo * r, so that every copy of this code contracts alike.
    const VT sum = up + lo, diag = sum + sum;
    VT piv = diag;
    piv -= lo * r;
    const VT scale = (VT)((MT)diag & absm) + (VT)((MT)lo & absm) + (VT)((MT)up & absm);
    bm |= ~((VT)((MT)piv & absm) > tiny * scale);
    r = up / piv;
    for (std::size_t c = 0; c < C; ++c) {
      VT v = rh[c];
      v -= lo * rp[c];
      rp[c] = v / piv;
    }
  }
  /// One back-substitution row: s = nn - rr s.
  template <class VT>
  static void back(const VT& rr, const VT& nn, VT& s) {
    s = nn - rr * s;
  }

  /// N x N transpose in place, r[i][k] -> r[k][i] (N = a piece's lanes): log2 N rounds of
  /// two-source shuffles in registers, round S pairing rows i and i + S (i & S == 0) and
  /// interleaving their blocks of S lanes. Moves only, so every form gives the same bits.
  template <std::size_t S, class VT, std::size_t... I>
  static void transpose_round(VT* r, std::index_sequence<I...>) {
    constexpr std::size_t N = sizeof...(I);
    for (std::size_t i = 0; i < N; ++i) {
      if ((i & S) != 0) continue;
      const VT lo = __builtin_shufflevector(r[i], r[i + S], ((I & S) != 0 ? N + I - S : I)...);
      const VT hi = __builtin_shufflevector(r[i], r[i + S], ((I & S) != 0 ? N + I : I + S)...);
      r[i] = lo;
      r[i + S] = hi;
    }
  }
  template <class VT>
  static void transpose(VT* r) {
    constexpr std::size_t N = sizeof(VT) / sizeof(Real);
    static_assert(N == 2 || N == 4 || N == 8);
    transpose_round<1>(r, std::make_index_sequence<N>{});
    if constexpr (N >= 4) transpose_round<2>(r, std::make_index_sequence<N>{});
    if constexpr (N >= 8) transpose_round<4>(r, std::make_index_sequence<N>{});
  }
  /// dst[k ds + i] = src[i ss + k] for i, k < 8: an 8 x 8 block transposed by NP x NP
  /// blocks in registers (to the lane layout: src + j0 with stride K, dst + 8 j0 with 8; back
  /// to the natural one: the strides swapped).
  template <isa L>
  static void transpose_8x8(const Real* src, std::size_t ss, Real* dst, std::size_t ds) {
    using W = VP<L>;
    constexpr std::size_t N = NP<L>;
    for (std::size_t a = 0; a < 8; a += N)
      for (std::size_t b = 0; b < 8; b += N) {
        W t[N];
        for (std::size_t i = 0; i < N; ++i) load(src + (a + i) * ss + b, t[i]);
        transpose(t);
        for (std::size_t k = 0; k < N; ++k) store(dst + (b + k) * ds + a, t[k]);
      }
  }
  /// Lane layout: dst[8 j + p] = src[p K + j], j < cnt (rounded up to 8; src has room).
  template <isa L>
  void to_lanes(const Real* src, Real* dst, std::size_t cnt) const {
    for (std::size_t j0 = 0; j0 < cnt; j0 += 8) transpose_8x8<L>(src + j0, K_, dst + j0 * P, P);
  }
  /// Natural layout: dst[p K + u] = src[8 u + p], u < cnt (a multiple of 8).
  template <isa L>
  void from_lanes(const Real* src, Real* dst, std::size_t cnt) const {
    for (std::size_t u0 = 0; u0 < cnt; u0 += 8) transpose_8x8<L>(src + u0 * P, P, dst + u0, K_);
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
    stream_copy(coef_.data() + pend_at_, pend_ + (pend_at_ - pend_base_), e - pend_at_);
    pend_at_ = e;
  }

  /// The Hermite step of one column of double for segments [0, cnt rounded down to a piece's
  /// lanes), at levels whose register holds NH <= 4 doubles (v3: 4, the baseline: 2): the
  /// coefficients of NH segments computed as vectors (the same operations as
  /// hermite_segment_by_products, so the same bits), then interleaved by NH x NH transposes
  /// (moves only) and stored a segment's 4 values at a time. GCC's own vectorization of the
  /// scalar loop interleaves with lane-crossing permutes, which made the step at v3 1.7x its
  /// time at v4 (at v4 its 8-wide loop is as fast as this). Ors the checks of the scalar
  /// loop into bad_; returns the segments done.
  template <isa L>
  std::size_t hermite_pieces(std::size_t cnt, const Real* h, const Real* sl, const Real* s,
                             const Real* yb, Real* a) {
    constexpr std::size_t NH = NP<L>;
    static_assert(NH == 2 || NH == 4);
    using H = lane_vector_t<Real, NH>;
    using MH = mask_of<H>;
    const MH absm = ~(MH)(-H{});  // all bits but the sign
    H one, lim, big, low, zero{};
    splat(Real(1), one);
    splat(Real(1.0 / 9007199254740992.0), lim);
    splat(std::numeric_limits<Real>::max(), big);
    splat(std::numeric_limits<Real>::min(), low);
    MH f{};
    std::size_t u = 0;
    for (; u + NH <= cnt; u += NH) {
      H hv, y0, slv, s0, s1;
      load(h + u, hv);
      load(yb + u, y0);
      load(sl + u, slv);
      load(s + u, s0);
      load(s + u + 1, s1);
      const H rh = one / hv;
      const H t = (s0 + s1 - slv - slv) * rh;
      H r[4] = {y0, s0, (slv - s0) * rh - t, t * rh};
      const H asl = (H)((MH)slv & absm), a3 = (H)((MH)r[3] & absm);
      // not finite: !(|v| <= max), true for NaN too, as in finite_value
      f |= (rh < lim) | ~((H)((MH)r[1] & absm) <= big) | ~((H)((MH)r[2] & absm) <= big) |
           ~(a3 <= big) | ((asl < low) & (slv != zero)) | ((a3 < low) & (r[3] != zero));
      for (std::size_t b = 0; b < 4; b += NH) transpose(r + b);
      for (std::size_t k = 0; k < NH; ++k)
        for (std::size_t b = 0; b < 4; b += NH) store(a + (u + k) * 4 + b, r[b + k]);
    }
    bool any = false;
    for (std::size_t i = 0; i < NH; ++i) any = any || f[i] != 0;
    bad_ |= static_cast<unsigned>(any);
    return u;
  }

  /// Hermite coefficients of segments B0 .. B0 + cnt - 1 from h[u], slopes sl[c * ls + u]
  /// and s[c * ss + u] (u <= cnt), into `coef` (sized at the start, not filled), or, with
  /// `to_pend`, into `pend` for streaming; with `append`, the breakpoints go to `xcopy`.
  template <isa L>
  void hermite(std::size_t B0, std::size_t cnt, const Real* h, const Real* sl, std::size_t ls,
               const Real* s, std::size_t ss, bool append, bool to_pend) {
    const Real* const yb = y_.data() + B0 * C;
    if (append && xcopy_) {
      // (reserved for every breakpoint by the caller: the resize does not move it) long
      // copies with streaming stores, as the coefficients: no read of the lines first
      const std::size_t at = xcopy_->size();
      xcopy_->resize(at + cnt);
      if (stream_)
        stream_copy(xcopy_->data() + at, x_.data() + B0, cnt);
      else
        std::copy_n(x_.data() + B0, cnt, xcopy_->data() + at);
    }
    if (to_pend) {
      pend_base_ = pend_at_ = B0 * seg;
      pend_end_ = (B0 + cnt) * seg;
    }
    Real* const a = to_pend ? pend_ : coef_.data() + B0 * seg;
    // By products with 1 / h only: where that is not normal a coefficient comes out
    // non-finite, and the caller reruns the serial sweep, which divides there. Likewise
    // when a chord slope or a_3 is subnormal or the span wider than 2^53 (K8's underflow
    // half, which the serial sweep tests exactly: hermite_underflows; a subnormal part of
    // a_2 beside a normal a_3 costs a_2 no relative precision).
    // The flags in an integer of Real's width, so that the vectorized loop ors them as its
    // comparison masks are, without packing 64-bit lanes to 32 bits every step.
    using flag = std::conditional_t<sizeof(Real) == 8, std::uint64_t, std::uint32_t>;
    flag f = 0;
    std::size_t u = 0;
    if constexpr (C == 1 && std::is_same_v<Real, double> && NP<L> <= 4)
      u = hermite_pieces<L>(cnt, h, sl, s, yb, a);
    for (; u < cnt; ++u) {
      const Real rh = Real(1) / h[u];
      f |= static_cast<flag>(rh < Real(1.0 / 9007199254740992.0));
      for (std::size_t c = 0; c < C; ++c) {
        Real* r = a + u * seg;
        hermite_segment_by_products(rh, Real(yb[u * C + c]), Real(sl[c * ls + u]), s[c * ss + u],
                                    s[c * ss + u + 1], r + c, C);
        f |= static_cast<flag>(!finite_value(r[C + c])) |
             static_cast<flag>(!finite_value(r[2 * C + c])) |
             static_cast<flag>(!finite_value(r[3 * C + c])) |
             static_cast<flag>(subnormal_nonzero(Real(sl[c * ls + u]))) |
             static_cast<flag>(subnormal_nonzero(r[3 * C + c]));
      }
    }
    bad_ |= static_cast<unsigned>(f != 0);
  }

  /// Serial forward rows (broadcast in one piece of level L: the lanes' code) from state
  /// (r, rp) over `cnt` rows with lower h[u], upper h[u - 1], right-hand sides rh[c * ls + u];
  /// results into R[u], N[u C + c].
  template <class VT, class MT>
  static void serial_fwd(VT& r, VT* rp, std::size_t cnt, const Real* h, const Real* rh,
                         std::size_t ls, Real* R, Real* N, MT& bm) {
    for (std::size_t u = 0; u < cnt; ++u) {
      VT lo, up, rv[C];
      splat(h[u], lo);
      splat(h[static_cast<std::ptrdiff_t>(u) - 1], up);
      for (std::size_t c = 0; c < C; ++c) splat(rh[c * ls + u], rv[c]);
      fwd(lo, up, rv, r, rp, bm);
      R[u] = r[0];
      for (std::size_t c = 0; c < C; ++c) N[u * C + c] = rp[c][0];
    }
  }
  /// Serial back substitution from s over `cnt` rows: S[c * ss + u].
  template <class VT>
  static void serial_back(VT* s, std::size_t cnt, const Real* R, const Real* N, Real* S,
                          std::size_t ss) {
    for (std::size_t u = cnt; u-- > 0;) {
      VT rr, nn;
      splat(R[u], rr);
      for (std::size_t c = 0; c < C; ++c) {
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
  /// Forward steps j0 .. j1 - 1 of every lane from state (r, rp), piece by piece; the
  /// warmup's and the lanes' rows run this same code, so that they round (and contract
  /// multiply-adds) alike.
  template <isa L>
  void forward_steps(std::size_t j0, std::size_t j1, VP<L>* r, VP<L> (*rp)[C], mask_of<VP<L>>* bm,
                     block_prefetch& f) {
    using W = VP<L>;
    constexpr std::size_t N = NP<L>;
    for (std::size_t j = j0; j < j1; ++j) {
      prefetch_step(f);
      const Real* const lo = LH_ + (j + 1) * P;
      const Real* const up = LH_ + j * P;
      for (std::size_t k = 0; k < G<L>; ++k) {
        W l, u, rh[C];
        load(lo + k * N, l);
        load(up + k * N, u);
        for (std::size_t c = 0; c < C; ++c) load(LB_ + (c * Jp_ + j) * P + k * N, rh[c]);
        fwd(l, u, rh, r[k], rp[k], bm[k]);
        store(LR_ + (j + 1) * P + k * N, r[k]);
        for (std::size_t c = 0; c < C; ++c)
          store(LN_ + (c * (J_ + 1) + j + 1) * P + k * N, rp[k][c]);
      }
    }
  }

  /// The forward chains of block q (first row B0) in the lanes, each verified against the
  /// true state (tr, tn) and recomputed when it differs; leaves the state after the block in
  /// (tr, tn). False when a pivot fails.
  template <isa L>
  [[nodiscard]] bool forward_block(std::size_t q, std::size_t B0) {
    using W = VP<L>;
    using MW = mask_of<W>;
    constexpr std::size_t N = NP<L>;
    // Lane layout: lane p's step j is row B0 + p K - W + j (natural index p K + j + 1).
    to_lanes<L>(hN_, LH_, J_ + 1);
    for (std::size_t c = 0; c < C; ++c) to_lanes<L>(rhN_ + c * Lp_ + 1, LB_ + c * Jp_ * P, J_);
    W r[G<L>]{}, rp[G<L>][C]{};
    MW bm[G<L>]{};
    std::fill_n(LR_, P, Real(0));
    for (std::size_t c = 0; c < C; ++c) std::fill_n(LN_ + c * (J_ + 1) * P, P, Real(0));
    block_prefetch f = prefetch_plan(B0);
    forward_steps<L>(0, W_, r, rp, bm, f);
    for (MW& m : bm) m = MW{};  // the warmup's pivots do not count
    forward_steps<L>(W_, J_, r, rp, bm, f);
    // Verify lane by lane against the true state; recompute a lane that differs.
    for (std::size_t p = 0; p < P; ++p) {
      bool match = !(q == 0 && p == 0 && W_ > 0) && same_bits(LR_[W_ * P + p], tr_);
      for (std::size_t c = 0; c < C && match; ++c)
        match = same_bits(LN_[(c * (J_ + 1) + W_) * P + p], tn_[c]);
      bool pivot_bad = bm[p / N][p % N] != 0;
      if (!match) {
        W r1, rp1[C];
        MW bm1{};
        splat(tr_, r1);
        for (std::size_t c = 0; c < C; ++c) splat(tn_[c], rp1[c]);
        for (std::size_t j = W_; j < J_; ++j) {
          W lo, up, rh[C];
          splat(LH_[(j + 1) * P + p], lo);
          splat(LH_[j * P + p], up);
          for (std::size_t c = 0; c < C; ++c) splat(LB_[(c * Jp_ + j) * P + p], rh[c]);
          fwd(lo, up, rh, r1, rp1, bm1);
          LR_[(j + 1) * P + p] = r1[0];
          for (std::size_t c = 0; c < C; ++c) LN_[(c * (J_ + 1) + j + 1) * P + p] = rp1[c][0];
        }
        pivot_bad = bm1[0] != 0;
      }
      if (pivot_bad) return false;
      tr_ = LR_[J_ * P + p];
      for (std::size_t c = 0; c < C; ++c) tn_[c] = LN_[(c * (J_ + 1) + J_) * P + p];
    }
    return true;
  }

  /// The forward rows past the block, for the last lane's back warmup.
  template <isa L>
  void rows_past_block() {
    using W = VP<L>;
    W r, rp[C];
    mask_of<W> bm{};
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
    using W = VP<L>;
    constexpr std::size_t N = NP<L>, GL = G<L>;
    W s[GL][C]{}, g[GL][C]{};
    // The warmup: lane p's rows are lane p + 1's first ones (shift_in), lane 7's the rows
    // past the block.
    for (std::size_t t = WB_; t-- > 0;) {
      const Real* const rrow = LR_ + (W_ + t + 1) * P;
      for (std::size_t k = 0; k < GL; ++k) {
        W a, b, rr, nn;
        load(rrow + k * N, a);
        if (k + 1 < GL)
          load(rrow + (k + 1) * N, b);
        else
          splat(lookR_[t], b);
        shift_in(a, b, rr);
        for (std::size_t c = 0; c < C; ++c) {
          const Real* const nrow = LN_ + (c * (J_ + 1) + W_ + t + 1) * P;
          load(nrow + k * N, a);
          if (k + 1 < GL)
            load(nrow + (k + 1) * N, b);
          else
            splat(lookN_[t * C + c], b);
          shift_in(a, b, nn);
          back(rr, nn, s[k][c]);
        }
      }
    }
    for (std::size_t k = 0; k < GL; ++k)
      for (std::size_t c = 0; c < C; ++c) g[k][c] = s[k][c];
    for (std::size_t j = J_; j-- > W_;)
      for (std::size_t k = 0; k < GL; ++k)
        for (std::size_t c = 0; c < C; ++c) {
          W rr, nn;
          load(LR_ + (j + 1) * P + k * N, rr);
          load(LN_ + (c * (J_ + 1) + j + 1) * P + k * N, nn);
          back(rr, nn, s[k][c]);
          store(LS_ + (c * K_ + (j - W_)) * P + k * N, s[k][c]);
        }
    for (std::size_t p = P - 1; p-- > 0;) {
      bool match = true;
      for (std::size_t c = 0; c < C && match; ++c)
        match = same_bits(Real(g[p / N][c][p % N]), LS_[c * K_ * P + p + 1]);
      if (match) continue;
      W s1[C];
      for (std::size_t c = 0; c < C; ++c) {
        splat(LS_[c * K_ * P + p + 1], s1[c]);
        g[p / N][c][p % N] = LS_[c * K_ * P + p + 1];
      }
      for (std::size_t j = J_; j-- > W_;) {
        W rr, nn;
        splat(LR_[(j + 1) * P + p], rr);
        for (std::size_t c = 0; c < C; ++c) {
          splat(LN_[(c * (J_ + 1) + j + 1) * P + p], nn);
          back(rr, nn, s1[c]);
          LS_[(c * K_ + (j - W_)) * P + p] = s1[c][0];
        }
      }
    }
    for (std::size_t c = 0; c < C; ++c) {
      gq_[q * C + c] = g[GL - 1][c][N - 1];
      vq_[q * C + c] = LS_[c * K_ * P];
      Real* sc = sN_ + c * (PK_ + 1);
      from_lanes<L>(LS_ + c * K_ * P, sc, K_);
      sc[PK_] = g[GL - 1][c][N - 1];
    }
  }

  /// The tail: rows BT .. n - 1 serially, row n (the end condition), back substitution from
  /// the exact s_n. False when a pivot fails.
  template <isa L, class LastRow>
  [[nodiscard]] bool run_tail(LastRow& last_row) {
    using W = VP<L>;
    const Real three(3);
    const std::size_t BT = 1 + Q_ * PK_, tl = n_ - BT;
    unsigned good = 1;
    Real hp = x_[BT] - x_[BT - 1];
    Real slp[C];
    for (std::size_t c = 0; c < C; ++c) slp[c] = (y_[BT * C + c] - y_[(BT - 1) * C + c]) / hp;
    W r, rp[C];
    mask_of<W> bm{};
    splat(tr_, r);
    for (std::size_t c = 0; c < C; ++c) splat(tn_[c], rp[c]);
    for (std::size_t u = 0; u < tl; ++u) {
      const std::size_t i = BT + u;
      const Real hi = x_[i + 1] - x_[i];
      good &= static_cast<unsigned>(hi > Real(0));
      tH_[u] = hi;
      W rh[C];
      for (std::size_t c = 0; c < C; ++c) {
        const Real y1 = y_[(i + 1) * C + c];
        good &= static_cast<unsigned>(finite_value(y1));
        const Real sl = (y1 - y_[i * C + c]) / hi;
        tSl_[c * tc_ + u] = sl;
        splat(three * (hi * slp[c] + hp * sl), rh[c]);
        slp[c] = sl;
      }
      W lo, up;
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
    W s[C];
    for (std::size_t c = 0; c < C; ++c) {
      splat(rn[c], s[c]);
      tS_[c * tc_ + tl] = rn[c];
    }
    serial_back(s, tl, tR_, tN_, tS_, tc_);
    hermite<L>(BT, tl, tH_, tSl_, tc_, tS_, tc_, true, false);
    return true;
  }

  /// Verifies each block's guess at its end against the true next slope, right to left; a
  /// block that differs is recomputed serially from its start state and the true value.
  /// Leaves s_1 in `next`.
  template <isa L>
  void repair_blocks() {
    using W = VP<L>;
    for (std::size_t c = 0; c < C; ++c) next_[c] = tS_[c * tc_];  // s_BT
    for (std::size_t q = Q_; q-- > 0;) {
      bool match = true;
      for (std::size_t c = 0; c < C && match; ++c) match = same_bits(gq_[q * C + c], next_[c]);
      if (!match) {
        const std::size_t B0 = 1 + q * PK_;
        natural(B0);
        W r, rp[C], s[C];
        mask_of<W> bm{};
        splat(fsR_[q], r);
        for (std::size_t c = 0; c < C; ++c) splat(fsN_[q * C + c], rp[c]);
        serial_fwd(r, rp, PK_, hN_ + W_ + 1, rhN_ + W_ + 1, Lp_, tR_, tN_, bm);
        for (std::size_t c = 0; c < C; ++c) {
          splat(next_[c], s[c]);
          sN_[c * (PK_ + 1) + PK_] = next_[c];
        }
        serial_back(s, PK_, tR_, tN_, sN_, PK_ + 1);
        hermite<L>(B0, PK_, hN_ + W_ + 1, slN_ + W_ + 1, Lp_, sN_, PK_ + 1, false, false);
        for (std::size_t c = 0; c < C; ++c) vq_[q * C + c] = sN_[c * (PK_ + 1)];
      }
      for (std::size_t c = 0; c < C; ++c) next_[c] = vq_[q * C + c];
    }
  }

  /// Segment 0 (row 0's slope from s_1).
  template <isa L>
  void first_segment(const Real& ratio0, const Real* rn0) {
    using W = VP<L>;
    const Real h0 = x_[1] - x_[0];
    Real sl0[C], s01[2 * C];
    W rr;
    splat(ratio0, rr);
    for (std::size_t c = 0; c < C; ++c) {
      sl0[c] = (y_[C + c] - y_[c]) / h0;
      W s, nn;
      splat(next_[c], s);
      splat(rn0[c], nn);
      back(rr, nn, s);
      s01[2 * c] = s[0];
      s01[2 * c + 1] = next_[c];
    }
    hermite<L>(0, 1, &h0, sl0, 1, s01, 2, false, false);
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
  // Streaming: coef[pend_at, pend_end) is still in `pend` (which holds coef[pend_base, ...)).
  const bool stream_;
  // Buffers, allocated once, in one kept scratch (memory.hpp: the same pages at every
  // construction, not fresh ones): natural-order inputs of a block (column planes), lane
  // layout (rows of 8 lanes, from a 64-byte boundary), the tail's rows, per block its start
  // state (ratio, rn), its guess g and first slope v; with streaming, `pend`.
  const std::size_t nat_n_, lane_n_, tail_n_, blocks_n_;
  scratch_buffer<Real> buf_;
  Real* const hN_ = buf_.data();      // h of row B0 - W - 1 + t
  Real* const slN_ = hN_ + Lp_;       // [C][Lp]: chord slopes
  Real* const rhN_ = slN_ + Lp_ * C;  // [C][Lp]: right-hand sides
  Real* const sN_ = rhN_ + Lp_ * C;   // [C][PK + 1]: the block's slopes s, and the next's first
  Real* const lookR_ = sN_ + (PK_ + 1) * C;  // forward rows past the block (lane 7's back warmup)
  Real* const lookN_ = lookR_ + WB_;         // [t * C + c]
  Real* const LH_ =
      aligned_rows(buf_.data() + nat_n_);  // [Jp][8]: h of the row before step j, then step j's
  Real* const LB_ = LH_ + Jp_ * P;         // [C][Jp][8]: step j's right-hand side inputs
  Real* const LR_ = LB_ + Jp_ * C * P;     // [J + 1][8]: ratio after step j - 1 (row 0: the guess)
  Real* const LN_ = LR_ + (J_ + 1) * P;    // [C][J + 1][8]: right-hand sides after step j - 1
  Real* const LS_ = LN_ + (J_ + 1) * C * P;  // [C][K][8]: slopes of the lanes' rows
  Real* const tR_ = buf_.data() + nat_n_ + lane_n_;
  Real* const tH_ = tR_ + tc_;
  Real* const tN_ = tH_ + tc_;       // [u * C + c]
  Real* const tSl_ = tN_ + tc_ * C;  // [C][tc]
  Real* const tS_ = tSl_ + tc_ * C;  // [C][tc]
  Real* const fsR_ = tR_ + tail_n_;
  Real* const fsN_ = fsR_ + Q_;
  Real* const gq_ = fsN_ + Q_ * C;
  Real* const vq_ = gq_ + Q_ * C;
  Real* const pend_ = fsR_ + blocks_n_;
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
