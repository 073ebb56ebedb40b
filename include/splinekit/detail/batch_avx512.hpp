// SPDX-License-Identifier: MIT
#pragma once
// The AVX-512 kernels (x86-64-v4) of the batch engine and of uniform_cubic_spline, with
// instruction-set intrinsics: compiled in every x86-64 GCC/Clang build (target attributes,
// detail/dispatch.hpp) and run where the dispatcher chose v4 (or the flags give AVX-512).
// Elsewhere (SPLINEKIT_AVX512_KERNELS undefined: other targets, other compilers) the portable
// kernels of batch_kernels.hpp and uniform_cubic_spline's scalar loop compute the same values.
// The arithmetic is written with the vector types' operators, so that the build contracts
// multiply-adds there exactly as in the scalar code (the dispatched wrappers: not at all).
// Not API.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <splinekit/detail/batch_table.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/isa.hpp>
#if defined(SPLINEKIT_HAVE_V4)
#define SPLINEKIT_AVX512_KERNELS 1
#include <immintrin.h>
#endif

#if defined(SPLINEKIT_AVX512_KERNELS)
namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// Prefetches the parameter one block past p (an integer address: it may lie past the array,
/// where a prefetch is harmless), so that the next block's check finds it in the cache (the
/// check reads the whole block before the kernel does; W1 from a cold cache:
/// docs/benchmarks.md).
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
SPLINEKIT_TARGET_V4 inline void eval_run_vec3(const segment_table<double>& t, std::size_t k,
                                              const double* u, std::size_t n, double* out) {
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

/// eval_sorted_walk for cubic pieces in 1 dimension, 8 points at a time without a branch per
/// segment: k is the segment of the previous group's last point (a lower bound for every
/// lane), and when the group's last point lies before x_{k+4} each lane's segment is
/// k + #{r in 1..3 : u >= x_{k+r}} (sorted and below x_{k+4}: exactly locate's answer). The
/// lanes take their segment's x_k and coefficients by masked broadcasts, then the same
/// Horner sequence as horner<4, 1> (vector operators: the build contracts them as it
/// contracts the scalar code). Groups that cross more segments, and the tail, walk point by
/// point (W3 eval-sorted, 10 points per segment, gains 2x: docs/benchmarks.md).
/// NT: whole aligned lines are written with non-temporal stores (the points before the first
/// aligned line walk one by one); the caller fences.
template <bool NT>
SPLINEKIT_TARGET_V4 inline std::size_t eval_walk8_cubic1(const segment_table<double>& t,
                                                         const double* u, std::size_t m,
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

/// The values (m = 0) of a one-column uniform_cubic_spline at u[0, i) into out, 8 points at a
/// time, for the largest i <= cnt that is a multiple of 8; returns i (the caller's scalar loop
/// takes the rest). The coefficients by four gathers, or for sorted groups within 5 spans by
/// one load and permutes; the same operations as uniform_cubic_eval::point(., 0) (vector
/// operators: the build contracts them alike). Random: the coefficients 64 points on are
/// prefetched. g: the grid (x0_, inv_h_, n_, local()), c: the coefficients.
template <bool Random, class Grid>
SPLINEKIT_TARGET_V4 inline std::size_t uniform_cubic_values8(const Grid& g, const double* c,
                                                             const double* u, std::size_t cnt,
                                                             double* out) noexcept {
  constexpr std::size_t ahead = 64;
  std::size_t i = 0;
  {
    {
      const double x0 = g.x0_, ih = g.inv_h_, top = static_cast<double>(g.n_ - 2);
      // 8 points at a time, the coefficients by four gathers; the same operations as
      // point(., 0) in the scalar loop below (vector operators: the build contracts them alike)
      const __m512d vx0 = _mm512_set1_pd(x0), vih = _mm512_set1_pd(ih);
      const __m512d vtop = _mm512_set1_pd(top), zero = _mm512_setzero_pd();
      const __m512d one = _mm512_set1_pd(1.0), four = _mm512_set1_pd(4.0);
      const __m512d six = _mm512_set1_pd(6.0), three = _mm512_set1_pd(3.0);
      const __m512d sixth = _mm512_set1_pd(1.0 / 6.0);
      const __m512d half = _mm512_set1_pd(0.5), vh = _mm512_set1_pd(g.h_);
      const __m512d vhi = _mm512_set1_pd(g.hi_);
      const __m512i vone = _mm512_set1_epi64(1);
      const __m512d vnear = _mm512_set1_pd(g.near_), vfar = _mm512_set1_pd(1.0 - g.near_);
      const double* y = g.y_;
      for (; i + 8 <= cnt; i += 8) {
        if constexpr (Random) {
          for (std::size_t q = i + ahead; q < i + ahead + 8 && q < cnt; ++q) {
            std::size_t kp;
            (void)g.local(u[q], kp);
            prefetch_read(c + kp);
            prefetch_read(c + kp + 3);
          }
        }
        const __m512d t = (_mm512_loadu_pd(u + i) - vx0) * vih;
        // the masked forms with explicit sources: GCC 12 warns about the unmasked ones'
        // undefined source operands (-Wmaybe-uninitialized)
        __m512d kf =
            _mm512_mask_roundscale_pd(zero, 0xFF, t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
        kf = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(kf, zero, _CMP_LT_OQ), kf, zero);
        kf = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(kf, vtop, _CMP_GT_OQ), kf, vtop);
        const __m512i k = _mm512_mask_cvttpd_epi64(_mm512_setzero_si512(), 0xFF, kf);
        // sorted: when the 8 points lie within 5 spans, their coefficients are all in
        // c[k0 .. k0 + 7], one load, and each lane's four come by permutes; else gathers
        // (one if-else that sets p0..p3 on both sides, so that no compiler sees a path
        // without them)
        std::size_t k0 = 0, k7 = 0;  // the spans of lanes 0 and 7, as the lanes compute them
        bool window = false;
        if constexpr (!Random) {
          (void)g.local(u[i], k0);
          (void)g.local(u[i + 7], k7);
          window = k7 - k0 <= 4 && k0 + 8 <= g.n_ + 2;
        }
        __m512d p0, p1, p2, p3;
        if (window) {
          const __m512d win = _mm512_loadu_pd(c + k0);
          const __m512i d = _mm512_sub_epi64(k, _mm512_set1_epi64(static_cast<long long>(k0)));
          const __m512i o1 = _mm512_set1_epi64(1);
          p0 = _mm512_mask_permutexvar_pd(zero, 0xFF, d, win);
          p1 = _mm512_mask_permutexvar_pd(zero, 0xFF, _mm512_add_epi64(d, o1), win);
          p2 = _mm512_mask_permutexvar_pd(zero, 0xFF, _mm512_add_epi64(d, _mm512_set1_epi64(2)),
                                          win);
          p3 = _mm512_mask_permutexvar_pd(zero, 0xFF, _mm512_add_epi64(d, _mm512_set1_epi64(3)),
                                          win);
        } else {
          p0 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c, 8);
          p1 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c + 1, 8);
          p2 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c + 2, 8);
          p3 = _mm512_mask_i64gather_pd(zero, 0xFF, k, c + 3, 8);
        }
        const __m512d f = t - kf, gf = one - f;
        const __m512d f2 = f * f, g2 = gf * gf;
        const __m512d w1 = four - six * f2 + three * f2 * f;
        const __m512d w2 = four - six * g2 + three * g2 * gf;
        __m512d v = (p0 * (g2 * gf) + p1 * w1 + p2 * w2 + p3 * (f2 * f)) * sixth;
        // at a grid point the sample itself (uniform_cubic_eval::key, the same operations):
        // r = k + (f >= 1/2), u == x0 + min(r, n-2) h or u == hi (then r = n-1), tested only
        // for groups with a lane whose f is within near_ of 0 or 1 (rare on generic
        // parameters; a select in every group, a permute of the samples' window or a gather
        // masked to no lane, cost 20-30 %); the selected lanes by a masked gather
        if (_mm512_cmp_pd_mask(f, vnear, _CMP_LE_OQ) | _mm512_cmp_pd_mask(f, vfar, _CMP_GE_OQ)) {
          const __mmask8 up = _mm512_cmp_pd_mask(f, half, _CMP_GE_OQ);
          const __m512d rf =
              _mm512_mask_min_pd(zero, 0xFF, _mm512_mask_add_pd(kf, up, kf, one), vtop);
          const __m512d vu = _mm512_loadu_pd(u + i);
          const __mmask8 on = _mm512_cmp_pd_mask(vu, vx0 + rf * vh, _CMP_EQ_OQ) |
                              _mm512_cmp_pd_mask(vu, vhi, _CMP_EQ_OQ);
          v = _mm512_mask_i64gather_pd(v, on, _mm512_mask_add_epi64(k, up, k, vone), y, 8);
        }
        _mm512_storeu_pd(out + i, v);
      }
    }
  }
  return i;
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
#endif
