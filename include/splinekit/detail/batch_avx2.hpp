// SPDX-License-Identifier: MIT
#pragma once
// The AVX2 kernels (x86-64-v3) of the batch engine and of uniform_cubic_spline: the 4-wide
// versions of batch_avx512.hpp's 8-wide walks, compiled in every x86-64 GCC/Clang build
// (target attributes, detail/dispatch.hpp) and run where the dispatcher chose v3 (or the
// flags give AVX2 + FMA but not AVX-512). The same operations as the scalar code, lane by
// lane, written with the vector types' operators (the dispatched wrappers do not contract
// them), so the same values. Not API.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <splinekit/detail/batch_table.hpp>
#include <splinekit/detail/platform.hpp>
#include <splinekit/isa.hpp>
#if defined(SPLINEKIT_HAVE_V3)
#define SPLINEKIT_AVX2_KERNELS 1
#include <immintrin.h>
#endif

#if defined(SPLINEKIT_AVX2_KERNELS)
namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// eval_walk8_cubic1 (batch_avx512.hpp) 4 points at a time: k is the segment of the previous
/// group's last point, and when the group's last point lies before x_{k+4} each lane's
/// segment is k + #{r in 1..3 : u >= x_{k+r}} (exactly locate's answer for sorted points);
/// the lanes take their segment's x_k and coefficients by blends of broadcasts, then
/// horner<4, 1>'s sequence. Groups that cross more segments, and the tail, walk point by
/// point. NT: whole aligned 32-byte stores are non-temporal; the caller fences.
template <bool NT>
SPLINEKIT_TARGET_V3 inline std::size_t eval_walk4_cubic1(const segment_table<double>& t,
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
      return eval_walk4_cubic1<false>(t, u, m, out, k);
    for (; i < m && reinterpret_cast<std::uintptr_t>(out + i) % 32 != 0; ++i) {
      while (!(u[i] < xb(k + 1))) ++k;
      horner<4, 1>(a + k * 4, u[i] - x[k], out + i, 4, 1);
    }
  }
  for (; i + 4 <= m; i += 4) {
    if (!(u[i + 3] < xb(k + 4))) {  // the group spans more than 4 segments: one by one
      for (std::size_t q = i; q < i + 4; ++q) {
        while (!(u[q] < xb(k + 1))) ++k;
        horner<4, 1>(a + k * 4, u[q] - x[k], out + q, 4, 1);
      }
      continue;
    }
    if ((i & 7) == 0)
      prefetch_read(reinterpret_cast<const char*>(u + i) + batch_block * sizeof(double));
    const __m256d v = _mm256_loadu_pd(u + i);
    const double* r0 = a + k * 4;
    __m256d xk = _mm256_set1_pd(x[k]);
    __m256d c0 = _mm256_set1_pd(r0[0]), c1 = _mm256_set1_pd(r0[1]);
    __m256d c2 = _mm256_set1_pd(r0[2]), c3 = _mm256_set1_pd(r0[3]);
    std::size_t step = 0;
    for (std::size_t r = 1; r <= 3; ++r) {
      const double xr = xb(k + r);
      const __m256d in = _mm256_cmp_pd(v, _mm256_set1_pd(xr), _CMP_GE_OQ);
      if (_mm256_movemask_pd(in) == 0) break;  // sorted: no lane reaches later segments
      const double* rr = a + (k + r) * 4;
      xk = _mm256_blendv_pd(xk, _mm256_set1_pd(xr), in);
      c0 = _mm256_blendv_pd(c0, _mm256_set1_pd(rr[0]), in);
      c1 = _mm256_blendv_pd(c1, _mm256_set1_pd(rr[1]), in);
      c2 = _mm256_blendv_pd(c2, _mm256_set1_pd(rr[2]), in);
      c3 = _mm256_blendv_pd(c3, _mm256_set1_pd(rr[3]), in);
      step = r;  // sorted: lane 3, the largest, is in every non-empty mask
    }
    const __m256d sv = v - xk;
    __m256d w = c3;
    w = w * sv + c2;
    w = w * sv + c1;
    w = w * sv + c0;
    if constexpr (NT)
      _mm256_stream_pd(out + i, w);
    else
      _mm256_storeu_pd(out + i, w);
    k += step;
  }
  for (; i < m; ++i) {  // at most 3 points (after an aligned head m need not be a multiple of 4)
    while (!(u[i] < xb(k + 1))) ++k;
    horner<4, 1>(a + k * 4, u[i] - x[k], out + i, 4, 1);
  }
  return k;
}

/// uniform_cubic_values8 (batch_avx512.hpp) 4 points at a time: the values (m = 0) of a
/// one-column uniform_cubic_spline at u[0, i) into out for the largest i <= cnt that is a
/// multiple of 4; returns i (the caller's scalar loop takes the rest). The coefficients by
/// four gathers (32-bit indices: grids of at most 2^31 samples, else 0 is returned), or by
/// broadcasts when a sorted group lies in one span; the same operations as
/// uniform_cubic_eval::point(., 0). Random: the coefficients 64 points on are prefetched.
template <bool Random, class Grid>
SPLINEKIT_TARGET_V3 inline std::size_t uniform_cubic_values4(const Grid& g, const double* c,
                                                             const double* u, std::size_t cnt,
                                                             double* out) noexcept {
  constexpr std::size_t ahead = 64;
  if (g.n_ > (std::size_t{1} << 31)) return 0;
  std::size_t i = 0;
  const double x0 = g.x0_, ih = g.inv_h_, top = static_cast<double>(g.n_ - 2);
  const __m256d vx0 = _mm256_set1_pd(x0), vih = _mm256_set1_pd(ih);
  const __m256d vtop = _mm256_set1_pd(top), zero = _mm256_setzero_pd();
  const __m256d one = _mm256_set1_pd(1.0), four = _mm256_set1_pd(4.0);
  const __m256d six = _mm256_set1_pd(6.0), three = _mm256_set1_pd(3.0);
  const __m256d sixth = _mm256_set1_pd(1.0 / 6.0);
  const __m256d half = _mm256_set1_pd(0.5), vh = _mm256_set1_pd(g.h_);
  const __m256d vhi = _mm256_set1_pd(g.hi_);
  const __m256d vnear = _mm256_set1_pd(g.near_), vfar = _mm256_set1_pd(1.0 - g.near_);
  const double* y = g.y_;
  for (; i + 4 <= cnt; i += 4) {
    if constexpr (Random) {
      for (std::size_t q = i + ahead; q < i + ahead + 4 && q < cnt; ++q) {
        std::size_t kp;
        (void)g.local(u[q], kp);
        prefetch_read(c + kp);
        prefetch_read(c + kp + 3);
      }
    }
    const __m256d t = (_mm256_loadu_pd(u + i) - vx0) * vih;
    __m256d kf = _mm256_round_pd(t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    kf = _mm256_blendv_pd(kf, zero, _mm256_cmp_pd(kf, zero, _CMP_LT_OQ));
    kf = _mm256_blendv_pd(kf, vtop, _mm256_cmp_pd(kf, vtop, _CMP_GT_OQ));
    __m256d p0, p1, p2, p3;
    std::size_t k0 = 0, k3 = 1;
    if constexpr (!Random) {
      (void)g.local(u[i], k0);
      (void)g.local(u[i + 3], k3);
    }
    if (k0 == k3) {  // sorted, one span: lanes 0 and 3 bound the others
      p0 = _mm256_set1_pd(c[k0]);
      p1 = _mm256_set1_pd(c[k0 + 1]);
      p2 = _mm256_set1_pd(c[k0 + 2]);
      p3 = _mm256_set1_pd(c[k0 + 3]);
    } else {
      // the masked forms with explicit sources: GCC 12 warns about the unmasked ones'
      // undefined source operands (-Wmaybe-uninitialized)
      const __m128i k = _mm256_cvttpd_epi32(kf);
      const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
      p0 = _mm256_mask_i32gather_pd(zero, c, k, all, 8);
      p1 = _mm256_mask_i32gather_pd(zero, c + 1, k, all, 8);
      p2 = _mm256_mask_i32gather_pd(zero, c + 2, k, all, 8);
      p3 = _mm256_mask_i32gather_pd(zero, c + 3, k, all, 8);
    }
    const __m256d f = t - kf, gf = one - f;
    const __m256d f2 = f * f, g2 = gf * gf;
    const __m256d w1 = four - six * f2 + three * f2 * f;
    const __m256d w2 = four - six * g2 + three * g2 * gf;
    __m256d v = (p0 * (g2 * gf) + p1 * w1 + p2 * w2 + p3 * (f2 * f)) * sixth;
    // at a grid point the sample itself (uniform_cubic_eval::key, the same operations):
    // r = k + (f >= 1/2), u == x0 + min(r, n-2) h or u == hi (then r = n-1), tested only for
    // groups with a lane whose f is within near_ of 0 or 1 (rare on generic parameters; a
    // select in every group costs 20-30 %); the selected lanes by a masked gather
    if (_mm256_movemask_pd(_mm256_or_pd(_mm256_cmp_pd(f, vnear, _CMP_LE_OQ),
                                        _mm256_cmp_pd(f, vfar, _CMP_GE_OQ))) != 0) {
      const __m256d up = _mm256_cmp_pd(f, half, _CMP_GE_OQ);
      const __m256d r = kf + _mm256_and_pd(up, one);
      const __m256d vu = _mm256_loadu_pd(u + i);
      const __m256d on =
          _mm256_or_pd(_mm256_cmp_pd(vu, vx0 + _mm256_min_pd(r, vtop) * vh, _CMP_EQ_OQ),
                       _mm256_cmp_pd(vu, vhi, _CMP_EQ_OQ));
      v = _mm256_mask_i32gather_pd(v, y, _mm256_cvttpd_epi32(r), on, 8);
    }
    _mm256_storeu_pd(out + i, v);
  }
  return i;
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
#endif
