// SPDX-License-Identifier: MIT
#pragma once
// Non-temporal (streaming) stores: results written to memory without being read first and
// without displacing the caches, for outputs too large to stay in them (batch evaluation,
// the coefficient arrays of long cubic splines). Not API.

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <splinekit/isa.hpp>
#include <type_traits>
#if defined(__SSE2__) || defined(_M_X64)
// Only the instruction sets used below: <immintrin.h> (every x86 extension, ~40k lines)
// where the build has AVX or dispatches to it, SSE2's header (~3.5k) otherwise.
#if defined(__AVX__) || defined(SPLINEKIT_DISPATCH)
#include <immintrin.h>
#else
#include <emmintrin.h>
#endif
#define SPLINEKIT_HAVE_STREAM_STORES 1
#endif

namespace splinekit::detail {

/// True when this build can write results with non-temporal (streaming) stores: x86-64
/// (SSE2 is part of the base ISA), for float and double.
template <std::floating_point Real>
[[nodiscard]] constexpr bool can_stream() noexcept {
#if defined(SPLINEKIT_HAVE_STREAM_STORES)
  return std::is_same_v<Real, double> || std::is_same_v<Real, float>;
#else
  return false;
#endif
}

#if defined(SPLINEKIT_HAVE_STREAM_STORES)
/// Whole 64-byte lines dst[0, n) = src[0, n) (dst line-aligned, n a multiple of a line's
/// values) by non-temporal stores of the widest register the translation unit's flags give.
template <std::floating_point Real>
inline void stream_lines(Real* dst, const Real* src, std::size_t n) noexcept {
  constexpr std::size_t per = 64 / sizeof(Real);
  for (std::size_t i = 0; i < n; i += per) {
    Real* q = dst + i;
    const Real* p = src + i;
    if constexpr (std::is_same_v<Real, double>) {
#if defined(__AVX512F__)
      _mm512_stream_pd(q, _mm512_loadu_pd(p));
#elif defined(__AVX__)
      _mm256_stream_pd(q, _mm256_loadu_pd(p));
      _mm256_stream_pd(q + 4, _mm256_loadu_pd(p + 4));
#else
      for (std::size_t k = 0; k < per; k += 2) _mm_stream_pd(q + k, _mm_loadu_pd(p + k));
#endif
    } else {
#if defined(__AVX512F__)
      _mm512_stream_ps(q, _mm512_loadu_ps(p));
#elif defined(__AVX__)
      _mm256_stream_ps(q, _mm256_loadu_ps(p));
      _mm256_stream_ps(q + 8, _mm256_loadu_ps(p + 8));
#else
      for (std::size_t k = 0; k < per; k += 4) _mm_stream_ps(q + k, _mm_loadu_ps(p + k));
#endif
    }
  }
}
#if defined(SPLINEKIT_DISPATCH)
/// stream_lines with 32-byte stores (x86-64-v3) and with 64-byte ones, one store a line
/// (x86-64-v4): the dispatched wrappers inline these; 16-byte stores (the baseline's)
/// took a third of W3 build's time at v4, at half the machine's streaming bandwidth.
template <std::floating_point Real>
SPLINEKIT_TARGET_V3 inline void stream_lines_v3(Real* dst, const Real* src,
                                                std::size_t n) noexcept {
  constexpr std::size_t per = 64 / sizeof(Real), half = per / 2;
  for (std::size_t i = 0; i < n; i += per) {
    if constexpr (std::is_same_v<Real, double>) {
      _mm256_stream_pd(dst + i, _mm256_loadu_pd(src + i));
      _mm256_stream_pd(dst + i + half, _mm256_loadu_pd(src + i + half));
    } else {
      _mm256_stream_ps(dst + i, _mm256_loadu_ps(src + i));
      _mm256_stream_ps(dst + i + half, _mm256_loadu_ps(src + i + half));
    }
  }
}
template <std::floating_point Real>
SPLINEKIT_TARGET_V4 inline void stream_lines_v4(Real* dst, const Real* src,
                                                std::size_t n) noexcept {
  constexpr std::size_t per = 64 / sizeof(Real);
  for (std::size_t i = 0; i < n; i += per) {
    if constexpr (std::is_same_v<Real, double>)
      _mm512_stream_pd(dst + i, _mm512_loadu_pd(src + i));
    else
      _mm512_stream_ps(dst + i, _mm512_loadu_ps(src + i));
  }
}
#endif
#endif

/// Copies src[0, n) to dst with non-temporal stores for the aligned middle (whole 64-byte
/// lines, by the widest stores of the active level: 64 bytes at v4, 32 at v3, else what the
/// translation unit's flags give), plain stores for the ends: the destination's lines are
/// written without being read first (no read-for-ownership) and do not displace the caches.
/// The caller issues stream_fence() before the results are used by another thread. Only
/// called when can_stream<Real>().
template <std::floating_point Real>
inline void stream_copy(Real* dst, const Real* src, std::size_t n) {
#if defined(SPLINEKIT_HAVE_STREAM_STORES)
  if constexpr (can_stream<Real>()) {
    constexpr std::size_t per = 64 / sizeof(Real);  // values per line
    std::size_t i = 0;
    if (reinterpret_cast<std::uintptr_t>(dst) % sizeof(Real) == 0) {
      while (i < n && reinterpret_cast<std::uintptr_t>(dst + i) % 64 != 0) {
        dst[i] = src[i];
        ++i;
      }
      const std::size_t lines = (n - i) / per * per;
#if defined(SPLINEKIT_DISPATCH)
      switch (active_isa()) {
        case isa::v4:
          stream_lines_v4(dst + i, src + i, lines);
          break;
        case isa::v3:
          stream_lines_v3(dst + i, src + i, lines);
          break;
        default:
          stream_lines(dst + i, src + i, lines);
          break;
      }
#else
      stream_lines(dst + i, src + i, lines);
#endif
      i += lines;
    }
    for (; i < n; ++i) dst[i] = src[i];
    return;
  }
#endif
  std::copy(src, src + n, dst);
}

/// Orders the streaming stores before what follows (they are weakly ordered).
inline void stream_fence() noexcept {
#if defined(SPLINEKIT_HAVE_STREAM_STORES)
  _mm_sfence();
#endif
}

}  // namespace splinekit::detail
