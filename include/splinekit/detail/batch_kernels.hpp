// SPDX-License-Identifier: MIT
#pragma once
// The batch engine behind batch.hpp: the block kernels that evaluate many parameters of a
// segment table (batch_table.hpp) at once, and the per-block checks. Not API.
//
// Sorted parameters: each block of parameters is checked once; when it is non-decreasing
// the kernel walks the segments, finds where each run of parameters in one segment ends
// (exponential search) and evaluates the run with the segment's coefficients held in
// registers, a loop the compiler vectorizes across points.
// At the levels v3 and v4 (detail/dispatch.hpp: chosen at run time, or by the build's flags)
// batch_avx2.hpp's and batch_avx512.hpp's kernels take some shapes (the same values); every
// kernel template below takes the level L, and eval_table calls the level's wrapper.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <splinekit/detail/batch_avx2.hpp>
#include <splinekit/detail/batch_avx512.hpp>
#include <splinekit/detail/batch_check.hpp>
#include <splinekit/detail/batch_table.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/memory.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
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

/// The span widths h in [lo, hi) on which the Taylor expansion of a degree-p B-spline span,
/// powers n = m..p of 1/h (the m-th derivative's coefficients C^(n)(x_k) / (n - m)!), with
/// control points of magnitude <= pmax, is evaluated by Horner's rule to rounding: no
/// coefficient, and no basis derivative it is made of, overflows, and none loses digits to
/// underflow where it matters. On span k the basis derivatives obey
/// |B^(n)| <= p^n 2^n / h^n (each derivative divides by a knot difference that contains the
/// span), so with h in [2^e, 2^(e+1)) and pmax < 2^(l+1):
///   overflow:  log2(p + 1) + n (1 + log2 p) - n e + max(l + 1, 0) < max_exponent;
///   underflow: a value rounded to the subnormal grid errs by denorm_min, worth at most
///              denorm_min (2h)^n max(pmax, 1) in the result, which must stay below
///              eps pmax h^-m: n (e + 1) + log2(p + 1) + 2 <= -min_exponent + min(l, 0).
/// Both are linear in n, so n = m and n = p decide. Spans a few ulps wide (K10: h ~ 1e-81
/// at degree 8, |B^(8)| ~ 1e648) fall below lo, spans far wider than the data's scale above
/// hi; batch_evaluator evaluates both by de Boor's algorithm. Computed once per curve (pmax
/// over all control points: the documented bound is relative to max|P|), so each span
/// costs two compares.
template <std::floating_point Real>
struct taylor_widths {
  Real lo = Real(0);
  Real hi = std::numeric_limits<Real>::infinity();
  [[nodiscard]] bool contains(Real h) const noexcept { return h >= lo && h < hi; }
};

template <std::floating_point Real>
[[nodiscard]] taylor_widths<Real> taylor_span_widths(Real pmax, std::size_t p, std::size_t m) {
  using lim = std::numeric_limits<Real>;
  taylor_widths<Real> r;
  if (!(pmax < lim::infinity())) return {Real(1), Real(0)};  // empty: nothing fits
  if (m > p || p == 0) return r;                             // constant coefficients only
  auto ceil_log2 = [](std::size_t v) {
    long long b = 0;
    while (b < 63 && (std::size_t{1} << b) < v) ++b;
    return b;
  };
  auto floor_div = [](long long a, long long b) {  // b > 0
    return a >= 0 ? a / b : -((-a + b - 1) / b);
  };
  const long long l = pmax > Real(0) ? static_cast<long long>(std::ilogb(pmax)) : 0;
  const long long terms = ceil_log2(p + 1), per = 1 + ceil_log2(p);
  long long e_lo = std::numeric_limits<int>::min(), e_hi = std::numeric_limits<int>::max();
  for (const auto n : {static_cast<long long>(m), static_cast<long long>(p)}) {
    if (n == 0) continue;
    // overflow: n e > terms + n per + max(l + 1, 0) - max_exponent
    e_lo = std::max(e_lo,
                    floor_div(terms + n * per + std::max(l + 1, 0LL) - lim::max_exponent, n) + 1);
    // underflow: n (e + 1) <= -min_exponent + min(l, 0) - terms - 2
    e_hi = std::min(e_hi, floor_div(-lim::min_exponent + std::min(l, 0LL) - terms - 2, n) - 1);
  }
  if (e_lo > e_hi) return {Real(1), Real(0)};
  // ldexp saturates to 0 and inf beyond the range, which keeps the meaning (h > 0, finite).
  r.lo = std::ldexp(Real(1), static_cast<int>(std::max(e_lo, -100000LL)));
  r.hi = std::ldexp(Real(1), static_cast<int>(std::min(e_hi + 1, 100000LL)));
  return r;
}

// ---------------------------------------------------------------- point kernels
/// All parameters of u[0..n) in segment k: the same coefficients for every point.
template <std::size_t O, std::size_t D, std::floating_point Real>
inline void eval_run(const segment_table<Real>& t, std::size_t k, const Real* u, std::size_t n,
                     Real* out) {
  const std::size_t o = O ? O : t.order;
  const std::size_t d = D ? D : t.dim;
  const Real* a = t.a + k * o * d;
  const Real xk = t.x[k];
  if constexpr (O != 0 && D != 0) {
    // copy into locals so the compiler keeps them in registers across the vector loop
    std::array<Real, O * D> c{};
    for (std::size_t i = 0; i < O * D; ++i) c[i] = a[i];
    for (std::size_t i = 0; i < n; ++i) {
      const Real s = u[i] - xk;
      for (std::size_t cc = 0; cc < D; ++cc) {
        Real v = c[(O - 1) * D + cc];
        for (std::size_t j = O - 1; j-- > 0;) v = v * s + c[j * D + cc];
        out[i * D + cc] = v;
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) horner<O, D>(a, u[i] - xk, out + i * d, o, d);
  }
}

/// Sorted parameters that cross a segment every few points: walk the segments point by
/// point (the walk's branch is taken once per segment; memory is read in order), the same
/// segment as locate and the same Horner sequence.
template <std::size_t O, std::size_t D, bool NT, isa L, std::floating_point Real>
inline void eval_sorted_walk(const segment_table<Real>& t, const Real* u, std::size_t m, Real* out,
                             std::size_t k) {
  const std::size_t o = O ? O : t.order;
  const std::size_t d = D ? D : t.dim;
  const std::size_t last = t.segments - 1;
#if defined(SPLINEKIT_AVX512_KERNELS)
  if constexpr (L == isa::v4 && O == 4 && D == 1 && std::is_same_v<Real, double>) {
    eval_walk8_cubic1<NT>(t, u, m, out, k);
    return;
  }
#endif
#if defined(SPLINEKIT_AVX2_KERNELS)
  if constexpr (L == isa::v3 && O == 4 && D == 1 && std::is_same_v<Real, double>) {
    eval_walk4_cubic1<NT>(t, u, m, out, k);
    return;
  }
#endif
  Real next = k < last ? t.x[k + 1] : std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const Real v = u[i];
    while (!(v < next)) {
      ++k;
      next = k < last ? t.x[k + 1] : std::numeric_limits<Real>::infinity();
    }
    horner<O, D>(t.a + k * o * d, v - t.x[k], out + i * d, o, d);
  }
}

/// Runs of quadratic and cubic 3-D pieces go through eval_run_vec3, with non-temporal stores
/// when NT.
template <std::size_t O, std::size_t D, bool NT, isa L, std::floating_point Real>
inline void eval_sorted(const segment_table<Real>& t, const Real* u, std::size_t m, Real* out) {
  const std::size_t d = D ? D : t.dim;
  std::size_t k = t.locate(u[0]);
  // Fewer than ~16 points per segment: runs are too short to pay for their search.
  if (m < 16 * (t.locate(u[m - 1]) - k + 1)) return eval_sorted_walk<O, D, NT, L>(t, u, m, out, k);
  std::size_t j = 0;
  for (;;) {
    const Real end =
        k + 1 < t.segments ? t.x[k + 1] : std::numeric_limits<Real>::infinity();  // u[j] < end
    std::size_t e = m;
    if (!(u[m - 1] < end)) {
      // exponential search for the first index with u >= end, then bisection
      std::size_t lo = j, step = 1;
      while (lo + step < m && u[lo + step] < end) {
        lo += step;
        step *= 2;
      }
      const std::size_t hi = std::min(lo + step, m);
      e = static_cast<std::size_t>(std::lower_bound(u + lo + 1, u + hi, end) - u);
    }
#if defined(SPLINEKIT_AVX512_KERNELS)
    if constexpr (L == isa::v4 && (O == 3 || O == 4) && D == 3 && std::is_same_v<Real, double>)
      eval_run_vec3<O, NT>(t, k, u + j, e - j, out + j * d);
    else
#endif
      eval_run<O, D>(t, k, u + j, e - j, out + j * d);
    if (e == m) return;
    j = e;
    k = (k + 2 >= t.segments || u[j] < t.x[k + 2]) ? k + 1 : t.locate(u[j]);
  }
}

template <std::size_t O, std::size_t D, std::floating_point Real>
inline void eval_random(const segment_table<Real>& t, const Real* u, std::size_t m, Real* out) {
  const std::size_t o = O ? O : t.order;
  const std::size_t d = D ? D : t.dim;
  // Large tables miss the cache on every point: prefetch a few points ahead so that the
  // misses of independent points overlap.
  constexpr std::size_t ahead = 8;
  const bool big = t.segments * o * d > (std::size_t{1} << 15);
  for (std::size_t i = 0; i < m; ++i) {
    if (big && i + ahead < m) {
      const std::size_t kp = t.locate(u[i + ahead]);
      prefetch_read(t.a + kp * o * d);
      prefetch_read(t.x + kp);
    }
    const std::size_t k = t.locate(u[i]);
    horner<O, D>(t.a + k * o * d, u[i] - t.x[k], out + i * d, o, d);
  }
}

/// Values per record for cubic pieces in `dim` dimensions: x_k, x_{k+1}, then the 4 dim
/// coefficients in the table's order, padded to whole 64-byte lines (dim 1: 6 values in
/// one line; dim 3: 14 values in two).
template <std::floating_point Real>
[[nodiscard]] constexpr std::size_t record_stride(std::size_t dim) noexcept {
  const std::size_t line = 64 / sizeof(Real);
  return (2 + 4 * dim + line - 1) / line * line;
}

/// Storage for the records: 64-byte aligned; large tables on huge pages (memory.hpp), so
/// that random access into tens of MB does not miss the TLB on every point (4 KB pages cover
/// 16 MB at most with Zen 5's L2 TLB). Holds trivially copyable values only.
template <std::floating_point Real>
class record_buffer {
 public:
  record_buffer() = default;
  record_buffer(const record_buffer&) = delete;
  record_buffer& operator=(const record_buffer&) = delete;
  record_buffer(record_buffer&& o) noexcept
      : p_(std::exchange(o.p_, nullptr)), bytes_(std::exchange(o.bytes_, 0)) {}
  record_buffer& operator=(record_buffer&& o) noexcept {
    std::swap(p_, o.p_);
    std::swap(bytes_, o.bytes_);
    return *this;
  }
  ~record_buffer() { release(); }
  [[nodiscard]] Real* data() const noexcept { return p_; }
  /// Replaces the contents by n uninitialized values.
  void allocate(std::size_t n) {
    release();
    const std::size_t bytes = n * sizeof(Real);
    p_ = static_cast<Real*>(wants_huge_pages(bytes) ? allocate_huge(bytes)
                                                    : allocate_aligned(bytes, 64));
    bytes_ = bytes;
  }

 private:
  void release() noexcept {
    if (wants_huge_pages(bytes_))
      free_huge(std::exchange(p_, nullptr), bytes_);
    else
      free_aligned(std::exchange(p_, nullptr));
    bytes_ = 0;
  }
  Real* p_ = nullptr;
  std::size_t bytes_ = 0;
};

/// Builds the random-access records of an order-4 table into `store` and points t.rec at
/// them.
template <std::floating_point Real>
void build_records(segment_table<Real>& t, record_buffer<Real>& store) {
  const std::size_t w = record_stride<Real>(t.dim);
  store.allocate(t.segments * w);
  Real* r = store.data();
  for (std::size_t k = 0; k < t.segments; ++k, r += w) {
    r[0] = t.x[k];
    r[1] = t.x[k + 1];
    for (std::size_t i = 0; i < 4 * t.dim; ++i) r[2 + i] = t.a[k * 4 * t.dim + i];
    for (std::size_t i = 2 + 4 * t.dim; i < w; ++i) r[i] = Real(0);
  }
  t.rec = store.data();
  t.rec_stride = w;
}

/// Random parameters through the records: the same segment as segment_table::locate (the
/// same compares, on x_j read from the records) and the same Horner sequence, so the
/// results are bit for bit those of eval_random. Two-stage prefetch: the bucket counts
/// 64 points ahead, the record 32 ahead.
template <std::size_t D, std::floating_point Real>
inline void eval_random_records(const segment_table<Real>& t, const Real* u, std::size_t m,
                                Real* out) {
  const std::size_t w = t.rec_stride, last = t.segments - 1;
  const Real* rec = t.rec;
  auto locate = [&](Real v) -> std::size_t {
    const std::size_t b = t.bucket(v);
    if (t.uniform) {
      std::size_t k = b < t.segments ? b : last;
      k -= static_cast<std::size_t>(k > 0 && v < rec[k * w]);
      k += static_cast<std::size_t>(k < last && !(v < rec[k * w + 1]));
      return k;
    }
    std::size_t lo = t.below[b];
    const std::size_t hi = t.below[b + 1];
    if (hi - lo <= 8) {
      std::size_t k = lo;
      for (std::size_t j = lo; j < hi; ++j) k += static_cast<std::size_t>(!(v < rec[j * w + 1]));
      return k;
    }
    std::size_t len = hi - lo + 1;
    while (len > 1) {
      const std::size_t half = len / 2;
      lo = !(v < rec[(lo + half) * w]) ? lo + half : lo;
      len -= half;
    }
    return lo;
  };
  // Prefetches that load nothing themselves: the bucket's guess for uniform tables (off by
  // at most one segment) `ahead` points ahead, the bucket's first candidate (its count
  // prefetched earlier) `near` ahead else. Uniform tables ask from further ahead, as the
  // guess needs no earlier load (64 measured faster than 32 and 96: docs/benchmarks.md,
  // "Measurements behind the kernels").
  constexpr std::size_t far = 64, near = 32, ahead = 64;
  for (std::size_t i = 0; i < m; ++i) {
    if (t.uniform) {
      if (i + ahead < m) {
        const std::size_t b = t.bucket(u[i + ahead]);
        // into L2 (locality 2): the record is used 64 points later, and L1 holds fewer lines
        // than are in flight (measured: docs/benchmarks.md)
        prefetch_read<prefetch_locality::moderate>(rec + (b < last ? b : last) * w);
      }
    } else if (i + near < m) {
      if (i + far < m) prefetch_read(t.below + t.bucket(u[i + far]));
      prefetch_read(rec + t.below[t.bucket(u[i + near])] * w);
    }
    const std::size_t k = t.segments == 1 ? 0 : locate(u[i]);
    const Real* r = rec + k * w;
    horner<4, D>(r + 2, u[i] - r[0], out + i * D, 4, D);
  }
}

// ---------------------------------------------------------------- blocks

/// One checked block's kernels: sorted walk, record-based random access, or plain random.
template <std::size_t O, std::size_t D, isa L, std::floating_point Real>
inline void eval_block(const segment_table<Real>& t, const Real* ub, std::size_t m, bool sorted,
                       Real* out) {
  if (sorted)
    eval_sorted<O, D, false, L>(t, ub, m, out);
  else if constexpr (O == 4 && D != 0)
    t.rec ? eval_random_records<D>(t, ub, m, out) : eval_random<O, D>(t, ub, m, out);
  else
    eval_random<O, D>(t, ub, m, out);
}

/// Values of the table at u[begin, end) into out (dim values per point), checked per block.
/// `stream`: non-temporal stores where they were measured to pay (D in 1..4 where
/// can_stream<Real>(); otherwise ignored): sorted runs of cubic 3-D pieces directly from the
/// registers (AVX-512 builds), random blocks through a staging buffer. The values are the
/// same either way; only how they reach memory differs.
template <std::size_t O, std::size_t D, isa L, std::floating_point Real>
inline void eval_table_range(const segment_table<Real>& t, const Real* u, std::size_t begin,
                             std::size_t end, Real* out, interval<Real> dom, boundary policy,
                             bool stream) {
  const std::size_t d = D ? D : t.dim;
  std::array<Real, batch_block> tmp;
  constexpr bool streamable = D != 0 && D <= 4 && can_stream<Real>();
  // A whole block is staged (at most 4 values per point: 64 KB of double, L2-resident), so
  // that the random kernels' prefetches run ahead across the block as they do unstaged.
  std::array<Real, streamable ? batch_block * D : 1> stage;
  for (std::size_t i = begin; i < end; i += batch_block) {
    const std::size_t m = std::min(batch_block, end - i);
    bool sorted = false;
    const Real* ub = check_block(u + i, m, dom, policy, tmp.data(), i, sorted);
    if constexpr (streamable) {
      if constexpr ((L == isa::v4 && ((O == 4 && (D == 1 || D == 3)) || (O == 3 && D == 3))) ||
                    (L == isa::v3 && O == 4 && D == 1)) {
        if constexpr (std::is_same_v<Real, double>) {
          // sorted blocks write their lines directly: long 3-D runs (eval_run_vec3) and
          // 1-D walks (eval_walk8_cubic1, eval_walk4_cubic1); other run shapes keep plain
          // stores
          if (stream && sorted) {
            eval_sorted<O, D, true, L>(t, ub, m, out + i * d);
            continue;
          }
        }
      }
      // Sorted blocks otherwise keep plain stores: staging them measured slower (short runs:
      // the copy costs more than the saved reads); random blocks gain (docs/benchmarks.md).
      if (stream && !sorted) {
        eval_block<O, D, L>(t, ub, m, sorted, stage.data());
        stream_copy(out + i * D, stage.data(), m * D);
        continue;
      }
    }
    eval_block<O, D, L>(t, ub, m, sorted, out + i * d);
  }
  if constexpr (streamable)
    if (stream) stream_fence();
}

/// eval_table_range at level L, one wrapper per level (detail/dispatch.hpp): compiled for
/// it, everything inlined.
#if defined(SPLINEKIT_DISPATCH)
template <std::size_t O, std::size_t D, std::floating_point Real>
SPLINEKIT_KERNEL_V3 void eval_table_v3(const segment_table<Real>& t, const Real* u,
                                       std::size_t begin, std::size_t end, Real* out,
                                       interval<Real> dom, boundary policy, bool stream) {
  eval_table_range<O, D, isa::v3>(t, u, begin, end, out, dom, policy, stream);
}
template <std::size_t O, std::size_t D, std::floating_point Real>
SPLINEKIT_KERNEL_V4 void eval_table_v4(const segment_table<Real>& t, const Real* u,
                                       std::size_t begin, std::size_t end, Real* out,
                                       interval<Real> dom, boundary policy, bool stream) {
  eval_table_range<O, D, isa::v4>(t, u, begin, end, out, dom, policy, stream);
}
#endif

/// eval_table_range at the active level.
template <std::size_t O, std::size_t D, std::floating_point Real>
void eval_table_at(const segment_table<Real>& t, const Real* u, std::size_t begin, std::size_t end,
                   Real* out, interval<Real> dom, boundary policy, bool stream) {
#if defined(SPLINEKIT_DISPATCH)
  // the shapes with kernels of their own (cubic in 1-4 dimensions, quadratic 3-D); the
  // generic orders stay at the baseline (each dispatched shape is compiled three times)
  if constexpr (O != 0 && (std::is_same_v<Real, double> || std::is_same_v<Real, float>)) {
    switch (active_isa()) {
      case isa::v4:
        return eval_table_v4<O, D>(t, u, begin, end, out, dom, policy, stream);
      case isa::v3:
        return eval_table_v3<O, D>(t, u, begin, end, out, dom, policy, stream);
      default:
        break;
    }
  }
#endif
  eval_table_range<O, D, static_cast<isa>(SPLINEKIT_NATIVE_ISA)>(t, u, begin, end, out, dom, policy,
                                                                 stream);
}

/// The parameters lo + width * ((i0 + j) / last) of batch_evaluator::eval_grid, j < n, into
/// u (a division per point: at the baseline 2 lanes wide, at v4 8), at the active level.
template <std::floating_point Real>
inline void fill_grid_at(Real* u, std::size_t i0, std::size_t n, Real lo, Real width, Real last) {
  for (std::size_t j = 0; j < n; ++j) u[j] = lo + width * (static_cast<Real>(i0 + j) / last);
}
#if defined(SPLINEKIT_DISPATCH)
template <std::floating_point Real>
SPLINEKIT_KERNEL_V3 void fill_grid_v3(Real* u, std::size_t i0, std::size_t n, Real lo, Real width,
                                      Real last) {
  fill_grid_at(u, i0, n, lo, width, last);
}
template <std::floating_point Real>
SPLINEKIT_KERNEL_V4 void fill_grid_v4(Real* u, std::size_t i0, std::size_t n, Real lo, Real width,
                                      Real last) {
  fill_grid_at(u, i0, n, lo, width, last);
}
#endif
template <std::floating_point Real>
void fill_grid(Real* u, std::size_t i0, std::size_t n, Real lo, Real width, Real last) {
#if defined(SPLINEKIT_DISPATCH)
  switch (active_isa()) {
    case isa::v4:
      return fill_grid_v4(u, i0, n, lo, width, last);
    case isa::v3:
      return fill_grid_v3(u, i0, n, lo, width, last);
    default:
      break;
  }
#endif
  fill_grid_at(u, i0, n, lo, width, last);
}

/// Dispatch to the kernels specialised for order 4 (cubic) and dim 1..4, and for order 3 in
/// 3 dimensions (the derivative of a cubic curve), else generic.
template <std::floating_point Real>
void eval_table(const segment_table<Real>& t, const Real* u, std::size_t begin, std::size_t end,
                Real* out, interval<Real> dom, boundary policy, bool stream = false) {
  using R = Real;
  // quadratic 3-D pieces: the first derivative of a cubic curve (W2)
  if (t.order == 3 && t.dim == 3)
    return eval_table_at<3, 3, R>(t, u, begin, end, out, dom, policy, stream);
  if (t.order == 4) {
    switch (t.dim) {
      case 1:
        return eval_table_at<4, 1, R>(t, u, begin, end, out, dom, policy, stream);
      case 2:
        return eval_table_at<4, 2, R>(t, u, begin, end, out, dom, policy, stream);
      case 3:
        return eval_table_at<4, 3, R>(t, u, begin, end, out, dom, policy, stream);
      case 4:
        return eval_table_at<4, 4, R>(t, u, begin, end, out, dom, policy, stream);
      default:
        break;
    }
  }
  switch (t.dim) {
    case 1:
      return eval_table_at<0, 1, R>(t, u, begin, end, out, dom, policy, stream);
    case 2:
      return eval_table_at<0, 2, R>(t, u, begin, end, out, dom, policy, stream);
    case 3:
      return eval_table_at<0, 3, R>(t, u, begin, end, out, dom, policy, stream);
    case 4:
      return eval_table_at<0, 4, R>(t, u, begin, end, out, dom, policy, stream);
    default:
      return eval_table_at<0, 0, R>(t, u, begin, end, out, dom, policy, stream);
  }
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
