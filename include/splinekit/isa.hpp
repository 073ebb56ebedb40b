// SPDX-License-Identifier: MIT
#pragma once
// The instruction-set level of the hot kernels (batch evaluation, the lane construction of
// long cubic splines, the uniform cubic spline's solver and evaluation): chosen once from the
// CPU at run time in a default x86-64 build, fixed by the compiler's flags otherwise.

#include <string_view>

namespace splinekit {

/// The x86-64 micro-architecture levels the kernels are compiled for.
///
/// `baseline`: x86-64 (SSE2), the portable code, also every non-x86 build (ARM, MSVC);
/// `v3`: x86-64-v3 (AVX2, FMA, BMI2); `v4`: x86-64-v4 (AVX-512 F, BW, CD, DQ, VL).
/// Every level gives the same bits: the dispatched kernels do not contract multiply-adds
/// (docs/dispatch.md), so a result does not depend on the CPU it was computed on — unless the
/// program defines SPLINEKIT_DISPATCH_FMA (dispatch_fma()).
enum class isa { baseline = 0, v3 = 1, v4 = 2 };

}  // namespace splinekit

#include <splinekit/detail/dispatch.hpp>  // IWYU pragma: export

namespace splinekit {

/// The level the kernels run at now. In a default x86-64 build (GCC or Clang, no -march
/// beyond x86-64-v2): the highest level the CPU supports, detected once (cpuid), unless the
/// environment variable SPLINEKIT_ISA (baseline, v3 or v4, read once at the first use)
/// or set_isa chose a lower one. In a build whose flags already give AVX2 + FMA
/// (-march=x86-64-v3, -march=native ...) or AVX-512, that level, with no dispatch; elsewhere
/// isa::baseline. Thread-safe, a relaxed atomic load.
///
///     if (splinekit::active_isa() == splinekit::isa::v4) ...
[[nodiscard]] inline isa active_isa() noexcept { return detail::active_isa(); }

/// True when set_isa(level) may choose `level`: the build has it (every level in a default
/// x86-64 build, only its own otherwise) and the CPU runs it.
[[nodiscard]] inline bool isa_supported(isa level) noexcept { return detail::isa_supported(level); }

/// Makes the kernels run at `level` from now on (all threads), e.g. to compare the levels
/// in a test or a benchmark; returns the level that was active. Results do not change.
/// @throws splinekit::invalid_input  when !isa_supported(level); the message names the
///         level and the highest one available
inline isa set_isa(isa level) { return detail::set_isa(level); }

/// True in a build that defined SPLINEKIT_DISPATCH_FMA (for every translation unit) and
/// dispatches: the v3 and v4 kernels then fuse multiply-adds, and their results differ from
/// the baseline's by rounding, within the bounds of docs/dispatch.md ("FMA"). False by
/// default: every level gives the baseline's bits.
[[nodiscard]] constexpr bool dispatch_fma() noexcept {
#if defined(SPLINEKIT_FMA_ACTIVE)
  return true;
#else
  return false;
#endif
}

/// "baseline", "v3" or "v4".
[[nodiscard]] constexpr std::string_view isa_name(isa level) noexcept {
  return detail::isa_name(level);
}

}  // namespace splinekit
