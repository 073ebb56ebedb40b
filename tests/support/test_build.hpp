// SPDX-License-Identifier: MIT
// What kind of build a test runs in, for the few tests whose random case counts are sized for
// an optimized build: under ASan/UBSan or TSan (the asan preset is Clang -O0 with both
// sanitizers, 20-40x slower) they run a fixed fraction of their random cases, while every
// structured edge case (degrees, end conditions, offsets, poles, seams) still runs. The ci
// preset runs every case.
#pragma once

#include <cstddef>

namespace splinekit::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif
#else
inline constexpr bool sanitized = false;
#endif

/// The number of random trials to run: `full` in an unsanitized build, `full / divisor`
/// (at least 1) under a sanitizer.
constexpr int random_trials(int full, int divisor) {
  if (!sanitized) return full;
  const int n = full / divisor;
  return n < 1 ? 1 : n;
}

}  // namespace splinekit::test
