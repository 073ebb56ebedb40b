// SPDX-License-Identifier: MIT
#pragma once
// The batch engine behind batch.hpp: a segment table (breakpoints + local Taylor coefficients,
// the ppoly layout) with an O(1) segment locator, and the block kernels that evaluate many
// parameters at once. Not API.
//
// Locating: the domain [x_0, x_S] is cut into B = S equal buckets; bucket(u) = floor((u - x_0)
// * B / (x_S - x_0)) is monotone in u (IEEE subtraction, multiplication by a positive constant
// and floor are all monotone), so the segment of u, which is the number of interior
// breakpoints <= u, lies between C[b] and C[b + 1], where C[b] counts the interior breakpoints
// whose bucket is below b. A few branch-free compares (or a branch-free bisection when a
// bucket holds many breakpoints) finish the job; the result is exactly what
// std::upper_bound gives. Uniform breakpoints (every bucket holds at most one, in the
// expected place) skip C entirely: two compares.
//
// Sorted parameters: each block of parameters is checked once; when it is non-decreasing
// the kernel walks the segments, finds where each run of parameters in one segment ends
// (exponential search) and evaluates the run with the segment's coefficients held in
// registers, a loop the compiler vectorizes across points.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <new>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif
// The AVX-512 kernels write their arithmetic with the vector types' operators (GCC and
// Clang), so that the build contracts multiply-adds there exactly as in the scalar code.
#if defined(__AVX512F__) && (defined(__GNUC__) || defined(__clang__))
#define SPLINEKIT_AVX512_KERNELS 1
#endif
#if defined(_MSC_VER)
#include <malloc.h>
#endif

namespace splinekit::detail {

/// Breakpoints and coefficients in the ppoly layout: segment k, power j, coordinate c at
/// a[(k * order + j) * dim + c], in the local variable s = u - x[k].
template <std::floating_point Real>
struct segment_table {
  const Real* x = nullptr;  // segments + 1 strictly increasing breakpoints
  const Real* a = nullptr;
  std::size_t segments = 0;
  std::size_t order = 0;
  std::size_t dim = 0;
  Real x0 = Real(0);
  Real inv_width = Real(0);  // buckets / (x_S - x_0)
  std::size_t buckets = 1;
  bool uniform = true;
  const std::uint32_t* below = nullptr;  // C[b], buckets + 1 values (non-uniform tables only)
  // Optional records for random access (cubic pieces of large tables): segment k's
  // x_k, x_{k+1} and coefficients in one 64-byte-aligned record of rec_stride values, so
  // that a random point touches one cache line (dim 1) instead of three (see
  // build_records).
  const Real* rec = nullptr;
  std::size_t rec_stride = 0;

  [[nodiscard]] std::size_t bucket(Real u) const noexcept {
    const Real f = (u - x0) * inv_width;
    // written so that huge or negative f (extrapolation) clamps instead of overflowing
    if (!(f >= Real(0))) return 0;
    if (!(f < static_cast<Real>(buckets))) return buckets - 1;
    return static_cast<std::size_t>(f);
  }

  /// The segment k with x_k <= u < x_{k+1}, clamped to [0, S-1] (u finite).
  [[nodiscard]] std::size_t locate(Real u) const noexcept {
    if (segments == 1) return 0;
    const std::size_t b = bucket(u);
    if (uniform) {
      std::size_t k = b < segments ? b : segments - 1;
      k -= static_cast<std::size_t>(k > 0 && u < x[k]);
      k += static_cast<std::size_t>(k + 1 < segments && !(u < x[k + 1]));
      return k;
    }
    std::size_t lo = below[b];
    const std::size_t hi = below[b + 1];
    if (hi - lo <= 8) {
      std::size_t k = lo;
      for (std::size_t j = lo + 1; j <= hi; ++j) k += static_cast<std::size_t>(!(u < x[j]));
      return k;
    }
    // branch-free bisection: the answer is the last j in [lo, hi] with x_j <= u (x_lo <= u)
    std::size_t len = hi - lo + 1;
    while (len > 1) {
      const std::size_t half = len / 2;
      lo = !(u < x[lo + half]) ? lo + half : lo;
      len -= half;
    }
    return lo;
  }
};

/// Owns the bucket counts of a segment_table and fills in its locator fields.
template <std::floating_point Real>
void build_locator(segment_table<Real>& t, std::vector<std::uint32_t>& below) {
  const std::size_t s = t.segments;
  t.x0 = t.x[0];
  t.buckets = s;
  t.inv_width = static_cast<Real>(s) / (t.x[s] - t.x[0]);
  if (!(t.inv_width < std::numeric_limits<Real>::infinity())) t.inv_width = Real(0);
  below.assign(s + 1, 0);
  for (std::size_t k = 1; k < s; ++k) ++below[t.bucket(t.x[k]) + 1];
  for (std::size_t b = 1; b <= s; ++b) below[b] += below[b - 1];
  bool uniform = true;
  for (std::size_t b = 0; b < s && uniform; ++b)
    uniform = below[b] + 1 >= b && below[b + 1] <= b + 1;
  t.uniform = uniform;
  if (uniform) {
    below.clear();
    below.shrink_to_fit();
    t.below = nullptr;
  } else {
    t.below = below.data();
  }
}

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
/// Horner on one segment: coefficients a (order x dim), local s, into out[0..dim).
/// O, D > 0 fix order and dim at compile time; 0 means "read them from the table".
template <std::size_t O, std::size_t D, std::floating_point Real>
inline void horner(const Real* a, Real s, Real* out, std::size_t order, std::size_t dim) {
  const std::size_t o = O ? O : order;
  const std::size_t d = D ? D : dim;
  for (std::size_t c = 0; c < d; ++c) {
    Real v = a[(o - 1) * d + c];
    for (std::size_t j = o - 1; j-- > 0;) v = v * s + a[j * d + c];
    out[c] = v;
  }
}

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

/// Parameters checked and evaluated together (check_block, eval_table_range).
inline constexpr std::size_t batch_block = 2048;

#if defined(SPLINEKIT_AVX512_KERNELS)
/// Prefetches the parameter one block past p (an integer address: it may lie past the array,
/// where a prefetch is harmless), so that the next block's check finds it in the cache: W1
/// sorted from a cold cache 2.1 -> 1.6 ns per point.
inline void prefetch_next_block(const double* p) noexcept {
  _mm_prefetch(reinterpret_cast<const char*>(reinterpret_cast<std::uintptr_t>(p) +
                                             batch_block * sizeof(double)),
               _MM_HINT_T0);
}

/// eval_run for quadratic (O = 3) or cubic (O = 4) pieces in 3 dimensions: 8 points at a
/// time, their x, y and z Horner sums (the same operations as horner<O, 3>, written with the
/// vector type's operators so that the build contracts them exactly as it contracts the
/// scalar code) interleaved into three whole 64-byte lines. NT: the lines are written with
/// non-temporal stores and the caller fences (stream_fence); otherwise plain stores. Points
/// before the first aligned line and after the last one use plain stores.
template <std::size_t O, bool NT>
inline void eval_run_vec3(const segment_table<double>& t, std::size_t k, const double* u,
                          std::size_t n, double* out) {
  static_assert(O == 3 || O == 4);
  const double* a = t.a + k * O * 3;
  const double xk = t.x[k];
  std::size_t i = 0;
  if (reinterpret_cast<std::uintptr_t>(out) % 8 == 0)
    while (i < n && reinterpret_cast<std::uintptr_t>(out + 3 * i) % 64 != 0) ++i;
  else
    i = n;
  for (std::size_t q = 0; q < i; ++q) horner<O, 3>(a, u[q] - xk, out + 3 * q, O, 3);
  if (i < n) {
    __m512d c[O * 3];
    for (std::size_t j = 0; j < O * 3; ++j) c[j] = _mm512_set1_pd(a[j]);
    const __m512d x0 = _mm512_set1_pd(xk);
    const __m512i i0 = _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10);
    const __m512i z0 = _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 0, 0);
    const __m512i i1 = _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5);
    const __m512i z1 = _mm512_setr_epi64(2, 0, 0, 3, 0, 0, 4, 0);
    const __m512i i2 = _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0);
    const __m512i z2 = _mm512_setr_epi64(0, 5, 0, 0, 6, 0, 0, 7);
    for (; i + 8 <= n; i += 8) {
      prefetch_next_block(u + i);
      const __m512d sv = _mm512_loadu_pd(u + i) - x0;
      __m512d v[3];
      for (std::size_t cc = 0; cc < 3; ++cc) {
        __m512d w = c[(O - 1) * 3 + cc];
        for (std::size_t j = O - 1; j-- > 0;) w = w * sv + c[j * 3 + cc];
        v[cc] = w;
      }
      double* o = out + 3 * i;
      const __m512d l0 =
          _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(v[0], i0, v[1]), 0x24, z0, v[2]);
      const __m512d l1 =
          _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(v[0], i1, v[1]), 0x49, z1, v[2]);
      const __m512d l2 =
          _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(v[0], i2, v[1]), 0x92, z2, v[2]);
      if constexpr (NT) {
        _mm512_stream_pd(o, l0);
        _mm512_stream_pd(o + 8, l1);
        _mm512_stream_pd(o + 16, l2);
      } else {
        _mm512_store_pd(o, l0);
        _mm512_store_pd(o + 8, l1);
        _mm512_store_pd(o + 16, l2);
      }
    }
  }
  for (; i < n; ++i) horner<O, 3>(a, u[i] - xk, out + 3 * i, O, 3);
}
#endif

#if defined(SPLINEKIT_AVX512_KERNELS)
/// eval_sorted_walk for cubic pieces in 1 dimension, 8 points at a time without a branch per
/// segment: k is the segment of the previous group's last point (a lower bound for every
/// lane), and when the group's last point lies before x_{k+4} each lane's segment is
/// k + #{r in 1..3 : u >= x_{k+r}} (sorted and below x_{k+4}: exactly locate's answer). The
/// lanes take their segment's x_k and coefficients by masked broadcasts, then the same
/// Horner sequence as horner<4, 1> (vector operators: the build contracts them as it
/// contracts the scalar code). Groups that cross more segments, and the tail, walk point by
/// point. W3 eval-sorted (10 points per segment): 2.8 -> 1.3 ns per point.
/// NT: whole aligned lines are written with non-temporal stores (the points before the first
/// aligned line walk one by one); the caller fences.
template <bool NT>
inline std::size_t eval_walk8_cubic1(const segment_table<double>& t, const double* u, std::size_t m,
                                     double* out, std::size_t k) {
  const std::size_t last = t.segments - 1;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double* x = t.x;
  const double* a = t.a;
  auto xb = [&](std::size_t j) { return j <= last ? x[j] : inf; };  // interior breakpoint j
  std::size_t i = 0;
  if constexpr (NT) {
    if (reinterpret_cast<std::uintptr_t>(out) % 8 != 0)
      return eval_walk8_cubic1<false>(t, u, m, out, k);
    for (; i < m && reinterpret_cast<std::uintptr_t>(out + i) % 64 != 0; ++i) {
      while (!(u[i] < xb(k + 1))) ++k;
      horner<4, 1>(a + k * 4, u[i] - x[k], out + i, 4, 1);
    }
  }
  for (; i + 8 <= m; i += 8) {
    if (!(u[i + 7] < xb(k + 4))) {  // the group spans more than 4 segments: one by one
      for (std::size_t q = i; q < i + 8; ++q) {
        while (!(u[q] < xb(k + 1))) ++k;
        horner<4, 1>(a + k * 4, u[q] - x[k], out + q, 4, 1);
      }
      continue;
    }
    prefetch_next_block(u + i);
    const __m512d v = _mm512_loadu_pd(u + i);
    const double* r0 = a + k * 4;
    __m512d xk = _mm512_set1_pd(x[k]);
    __m512d c0 = _mm512_set1_pd(r0[0]), c1 = _mm512_set1_pd(r0[1]);
    __m512d c2 = _mm512_set1_pd(r0[2]), c3 = _mm512_set1_pd(r0[3]);
    std::size_t step = 0;
    for (std::size_t r = 1; r <= 3; ++r) {
      const double xr = xb(k + r);
      const __mmask8 in = _mm512_cmp_pd_mask(v, _mm512_set1_pd(xr), _CMP_GE_OQ);
      if (in == 0) break;  // sorted: no lane reaches the later segments either
      const double* rr = a + (k + r) * 4;
      xk = _mm512_mask_mov_pd(xk, in, _mm512_set1_pd(xr));
      c0 = _mm512_mask_mov_pd(c0, in, _mm512_set1_pd(rr[0]));
      c1 = _mm512_mask_mov_pd(c1, in, _mm512_set1_pd(rr[1]));
      c2 = _mm512_mask_mov_pd(c2, in, _mm512_set1_pd(rr[2]));
      c3 = _mm512_mask_mov_pd(c3, in, _mm512_set1_pd(rr[3]));
      step = r;  // sorted: lane 7, the largest, is in every non-empty mask
    }
    const __m512d sv = v - xk;
    __m512d w = c3;
    w = w * sv + c2;
    w = w * sv + c1;
    w = w * sv + c0;
    if constexpr (NT)
      _mm512_stream_pd(out + i, w);
    else
      _mm512_storeu_pd(out + i, w);
    k += step;
  }
  for (; i < m; ++i) {  // at most 7 points: after an aligned head, m need not be a multiple of 8
    while (!(u[i] < xb(k + 1))) ++k;
    horner<4, 1>(a + k * 4, u[i] - x[k], out + i, 4, 1);
  }
  return k;
}
#endif

/// Sorted parameters that cross a segment every few points: walk the segments point by
/// point (the walk's branch is taken once per segment; memory is read in order), the same
/// segment as locate and the same Horner sequence.
template <std::size_t O, std::size_t D, bool NT = false, std::floating_point Real>
inline void eval_sorted_walk(const segment_table<Real>& t, const Real* u, std::size_t m, Real* out,
                             std::size_t k) {
  const std::size_t o = O ? O : t.order;
  const std::size_t d = D ? D : t.dim;
  const std::size_t last = t.segments - 1;
#if defined(SPLINEKIT_AVX512_KERNELS)
  if constexpr (O == 4 && D == 1 && std::is_same_v<Real, double>) {
    eval_walk8_cubic1<NT>(t, u, m, out, k);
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
template <std::size_t O, std::size_t D, bool NT = false, std::floating_point Real>
inline void eval_sorted(const segment_table<Real>& t, const Real* u, std::size_t m, Real* out) {
  const std::size_t d = D ? D : t.dim;
  std::size_t k = t.locate(u[0]);
  // Fewer than ~16 points per segment: runs are too short to pay for their search.
  if (m < 16 * (t.locate(u[m - 1]) - k + 1)) return eval_sorted_walk<O, D, NT>(t, u, m, out, k);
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
    if constexpr ((O == 3 || O == 4) && D == 3 && std::is_same_v<Real, double>)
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
      __builtin_prefetch(t.a + kp * o * d);
      __builtin_prefetch(t.x + kp);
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

/// Storage for the records: 64-byte aligned; tables of several MB are aligned to 2 MB and,
/// on Linux, advised to use transparent huge pages, so that random access into tens of MB
/// does not miss the TLB on every point (4 KB pages cover 16 MB at most with Zen 5's L2 TLB).
/// Holds trivially copyable values only.
template <std::floating_point Real>
class record_buffer {
 public:
  record_buffer() = default;
  record_buffer(const record_buffer&) = delete;
  record_buffer& operator=(const record_buffer&) = delete;
  record_buffer(record_buffer&& o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
  record_buffer& operator=(record_buffer&& o) noexcept {
    std::swap(p_, o.p_);
    return *this;
  }
  ~record_buffer() { release(p_); }
  [[nodiscard]] Real* data() const noexcept { return p_; }
  /// Replaces the contents by n uninitialized values.
  void allocate(std::size_t n) {
    release(std::exchange(p_, nullptr));
    const std::size_t bytes = n * sizeof(Real);
    constexpr std::size_t huge = std::size_t{2} << 20;
    const std::size_t align = bytes >= 4 * huge ? huge : 64;
    const std::size_t rounded = (bytes + align - 1) / align * align;
#if defined(_MSC_VER)
    p_ = static_cast<Real*>(_aligned_malloc(rounded, align));
#else
    p_ = static_cast<Real*>(std::aligned_alloc(align, rounded));
#endif
    if (!p_) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (align == huge) (void)madvise(p_, rounded, MADV_HUGEPAGE);  // advice only
#endif
  }

 private:
  static void release(Real* p) noexcept {
#if defined(_MSC_VER)
    _aligned_free(p);
#else
    std::free(p);
#endif
  }
  Real* p_ = nullptr;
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
  // guess needs no earlier load: W3u eval-random 12.7/13.7/13.7 -> 11.3/11.8/12.1 ns per
  // point with 64 instead of 32 (alternating runs, 2026-12-17; 96: 13.6/12.0/11.8).
  constexpr std::size_t far = 64, near = 32, ahead = 64;
  for (std::size_t i = 0; i < m; ++i) {
    if (t.uniform) {
      if (i + ahead < m) {
        const std::size_t b = t.bucket(u[i + ahead]);
        // into L2 (locality 2): W3u eval-random 12.9/20.9/21.3/13.6/21.9 -> 12.2/17.8/11.8/
        // 12.4/16.6 ns per point, alternating runs on a loaded machine (load 4-5)
        __builtin_prefetch(rec + (b < last ? b : last) * w, 0, 2);
      }
    } else if (i + near < m) {
      if (i + far < m) __builtin_prefetch(t.below + t.bucket(u[i + far]));
      __builtin_prefetch(rec + t.below[t.bucket(u[i + near])] * w);
    }
    const std::size_t k = t.segments == 1 ? 0 : locate(u[i]);
    const Real* r = rec + k * w;
    horner<4, D>(r + 2, u[i] - r[0], out + i * D, 4, D);
  }
}

// ---------------------------------------------------------------- checks, blocks, threads

/// Checks a block against the domain and the policy (NaN always throws). Returns the
/// parameters to use: u itself, or a clamped copy in `tmp`. `sorted` says whether they are
/// non-decreasing (also across from the previous block's last value, `prev`).
template <std::floating_point Real>
const Real* check_block(const Real* u, std::size_t m, interval<Real> dom, boundary policy,
                        Real* tmp, std::size_t offset, bool& sorted) {
  // First one compare per value: !(u[i] >= u[i-1]) is also true next to a NaN, so a block
  // that passes is non-decreasing and NaN-free (u[0] included when m > 1), and lies in the
  // domain exactly when its ends do. Other blocks check every value. 64-bit flags, the width
  // of a double's compare mask, so the loops vectorize without packing masks.
  std::uint64_t down = 0;
  for (std::size_t i = 1; i < m; ++i) down |= static_cast<std::uint64_t>(!(u[i] >= u[i - 1]));
  sorted = down == 0;
  std::uint64_t outside = 0;
  if (sorted) {
    outside = static_cast<std::uint64_t>(!(u[0] >= dom.lo)) |
              static_cast<std::uint64_t>(!(u[m - 1] <= dom.hi));
  } else {
    for (std::size_t i = 0; i < m; ++i)
      outside |= static_cast<std::uint64_t>(!(u[i] >= dom.lo)) |
                 static_cast<std::uint64_t>(!(u[i] <= dom.hi));
  }
  if (outside == 0) return u;
  bool clamp = false;
  for (std::size_t i = 0; i < m; ++i) {
    if (dom.contains(u[i])) continue;
    if (!detail::is_finite(u[i]))
      throw out_of_domain(detail::cat("u[", offset + i, "] = ", u[i], " is not finite"));
    if (policy == boundary::error)
      throw out_of_domain(detail::cat("u[", offset + i, "] = ", u[i], " is outside the domain [",
                                      dom.lo, ", ", dom.hi, "]"));
    clamp = clamp || policy == boundary::clamp;
  }
  if (!clamp) return u;
  for (std::size_t i = 0; i < m; ++i) tmp[i] = std::clamp(u[i], dom.lo, dom.hi);
  return tmp;  // clamping keeps the order: `sorted` stays valid
}

/// Runs f(begin, end) over [0, n) on `threads` threads (the caller's thread included), in
/// contiguous chunks; the first exception thrown by any chunk is rethrown.
template <class F>
void parallel_chunks(std::size_t n, unsigned threads, F&& f) {
  constexpr std::size_t min_chunk = 16384;  // below this a thread costs more than it saves
  std::size_t use = threads == 0 ? 1 : threads;
  use = std::min<std::size_t>(use, std::max<std::size_t>(1, n / min_chunk));
  if (use <= 1) {
    f(std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(use);
  const std::size_t chunk = (n + use - 1) / use;
  {
    std::vector<std::jthread> pool;
    pool.reserve(use - 1);
    for (std::size_t w = 1; w < use; ++w)
      pool.emplace_back([&, w] {
        try {
          f(std::min(n, w * chunk), std::min(n, (w + 1) * chunk));
        } catch (...) {
          errors[w] = std::current_exception();
        }
      });
    try {
      f(std::size_t{0}, std::min(n, chunk));
    } catch (...) {
      errors[0] = std::current_exception();
    }
  }  // joins
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// One checked block's kernels: sorted walk, record-based random access, or plain random.
template <std::size_t O, std::size_t D, std::floating_point Real>
inline void eval_block(const segment_table<Real>& t, const Real* ub, std::size_t m, bool sorted,
                       Real* out) {
  if (sorted)
    eval_sorted<O, D>(t, ub, m, out);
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
template <std::size_t O, std::size_t D, std::floating_point Real>
void eval_table_range(const segment_table<Real>& t, const Real* u, std::size_t begin,
                      std::size_t end, Real* out, interval<Real> dom, boundary policy,
                      bool stream = false) {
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
#if defined(SPLINEKIT_AVX512_KERNELS)
      if constexpr (((O == 4 && (D == 1 || D == 3)) || (O == 3 && D == 3)) &&
                    std::is_same_v<Real, double>) {
        // sorted blocks write their lines directly: long 3-D runs (eval_run_vec3) and
        // 1-D walks (eval_walk8_cubic1); other run shapes keep plain stores
        if (stream && sorted) {
          eval_sorted<O, D, true>(t, ub, m, out + i * d);
          continue;
        }
      }
#endif
      // Sorted blocks otherwise keep plain stores: staging them measured slower (W3 eval-sorted,
      // dim 1, short runs: 2.9 -> 3.3 ns per point); random blocks gain (W3u 12.4 -> 11.5).
      if (stream && !sorted) {
        eval_block<O, D>(t, ub, m, sorted, stage.data());
        stream_copy(out + i * D, stage.data(), m * D);
        continue;
      }
    }
    eval_block<O, D>(t, ub, m, sorted, out + i * d);
  }
  if constexpr (streamable)
    if (stream) stream_fence();
}

/// Dispatch to the kernels specialised for order 4 (cubic) and dim 1..4, and for order 3 in
/// 3 dimensions (the derivative of a cubic curve), else generic.
template <std::floating_point Real>
void eval_table(const segment_table<Real>& t, const Real* u, std::size_t begin, std::size_t end,
                Real* out, interval<Real> dom, boundary policy, bool stream = false) {
  // quadratic 3-D pieces: the first derivative of a cubic curve (W2)
  if (t.order == 3 && t.dim == 3)
    return eval_table_range<3, 3>(t, u, begin, end, out, dom, policy, stream);
  if (t.order == 4) {
    switch (t.dim) {
      case 1:
        return eval_table_range<4, 1>(t, u, begin, end, out, dom, policy, stream);
      case 2:
        return eval_table_range<4, 2>(t, u, begin, end, out, dom, policy, stream);
      case 3:
        return eval_table_range<4, 3>(t, u, begin, end, out, dom, policy, stream);
      case 4:
        return eval_table_range<4, 4>(t, u, begin, end, out, dom, policy, stream);
      default:
        break;
    }
  }
  switch (t.dim) {
    case 1:
      return eval_table_range<0, 1>(t, u, begin, end, out, dom, policy, stream);
    case 2:
      return eval_table_range<0, 2>(t, u, begin, end, out, dom, policy, stream);
    case 3:
      return eval_table_range<0, 3>(t, u, begin, end, out, dom, policy, stream);
    case 4:
      return eval_table_range<0, 4>(t, u, begin, end, out, dom, policy, stream);
    default:
      return eval_table_range<0, 0>(t, u, begin, end, out, dom, policy, stream);
  }
}

}  // namespace splinekit::detail
