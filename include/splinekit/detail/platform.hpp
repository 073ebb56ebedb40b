// SPDX-License-Identifier: MIT
#pragma once
// The one home of compiler- and platform-specific hints that are not an instruction set's
// (those live in the ISA files: batch_avx2.hpp, batch_avx512.hpp, stream_store.hpp; the run-time
// choice of the level in dispatch.hpp).
// Every hint has a portable fallback that does nothing, so that the library builds with any
// C++20 compiler (MSVC included) and only loses speed there. Not API.

/// On a function that runs only on an error path: out of line, and laid out away from the
/// hot code (GCC, Clang; nothing elsewhere).
#if defined(__GNUC__) || defined(__clang__)
#define SPLINEKIT_COLD __attribute__((noinline, cold))
#else
#define SPLINEKIT_COLD
#endif

namespace splinekit::detail {

/// Locality of a prefetched line: how long it should stay in the caches (GCC's and Clang's
/// third argument of __builtin_prefetch: 3 all levels, 2 L2 and beyond, 0 not at all).
enum class prefetch_locality { none = 0, low = 1, moderate = 2, high = 3 };

/// Asks for the cache line of p to be read soon. A hint: no effect on results, and nothing
/// where the compiler has no prefetch builtin.
template <prefetch_locality L = prefetch_locality::high>
inline void prefetch_read(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, 0, static_cast<int>(L));
#else
  (void)p;
#endif
}

/// Asks for the cache line of p to be written soon (fetched for ownership). A hint, as
/// prefetch_read.
template <prefetch_locality L = prefetch_locality::high>
inline void prefetch_write(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, 1, static_cast<int>(L));
#else
  (void)p;
#endif
}

}  // namespace splinekit::detail
