// SPDX-License-Identifier: MIT
#pragma once
// Runtime dispatch of the hot kernels to x86-64 baseline, v3 (AVX2 + FMA) or v4 (AVX-512),
// header-only: each dispatched entry point has one wrapper per level, compiled with GCC's or
// Clang's `target` attribute and `flatten` (everything it calls is inlined into it, so it is
// compiled for that level), and a switch on the level chosen once from the CPU (isa.hpp).
// The wrappers do not contract multiply-adds (GCC: optimize("fp-contract=off"); Clang: the
// kernel files' `#pragma clang fp contract(off)`), so every level computes the baseline's
// bits and batch results equal the point-by-point ones. Where the compiler's flags already
// give AVX2 + FMA or AVX-512 (-march=native) there is no dispatch: the kernels of that level
// are compiled directly (SPLINEKIT_NATIVE_ISA). docs/dispatch.md. Not API.
//
// SPLINEKIT_NO_DISPATCH (defined by the user) turns the dispatch off: the portable kernels.
// Included by isa.hpp (after the enum), which the kernel files include.

#include <atomic>
#include <cstdlib>
#include <splinekit/error.hpp>
#include <string>
#include <string_view>

// SPLINEKIT_NATIVE_ISA: the level the compiler's flags give (0, 1, 2). SPLINEKIT_DISPATCH:
// the v3 and v4 wrappers exist and are chosen at run time.
#if (defined(__x86_64__) || defined(__amd64__)) && (defined(__GNUC__) || defined(__clang__))
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512CD__) && \
    defined(__AVX512DQ__) && defined(__AVX512VL__) && defined(__AVX2__) && defined(__FMA__)
#define SPLINEKIT_NATIVE_ISA 2
#elif defined(__AVX2__) && defined(__FMA__)
#define SPLINEKIT_NATIVE_ISA 1
#else
#define SPLINEKIT_NATIVE_ISA 0
#if !defined(SPLINEKIT_NO_DISPATCH) && \
    ((defined(__clang__) && __clang_major__ >= 11) || (!defined(__clang__) && __GNUC__ >= 11))
#define SPLINEKIT_DISPATCH 1
#endif
#endif
#else
#define SPLINEKIT_NATIVE_ISA 0
#endif

// The ISA lists of the levels (not "arch=...": a changed arch would keep GCC from inlining
// the library's plain inline functions into the wrappers).
#define SPLINEKIT_ISA_V3_LIST "avx2,fma,bmi,bmi2,lzcnt,popcnt,f16c,movbe"
#define SPLINEKIT_ISA_V4_LIST SPLINEKIT_ISA_V3_LIST ",avx512f,avx512bw,avx512cd,avx512dq,avx512vl"

#if defined(SPLINEKIT_DISPATCH)
// On functions with intrinsics of a level (they may be called only from that level's code).
#define SPLINEKIT_TARGET_V3 __attribute__((target(SPLINEKIT_ISA_V3_LIST)))
#define SPLINEKIT_TARGET_V4 __attribute__((target(SPLINEKIT_ISA_V4_LIST)))
// On the wrappers: the level, everything inlined, no contraction.
#if defined(__clang__)
// (contraction is decided per expression: the kernel files' pragma, below)
#define SPLINEKIT_KERNEL_V3 __attribute__((target(SPLINEKIT_ISA_V3_LIST), flatten, noinline))
#define SPLINEKIT_KERNEL_V4 __attribute__((target(SPLINEKIT_ISA_V4_LIST), flatten, noinline))
#elif defined(SPLINEKIT_DISPATCH_FMA)
// GCC with SPLINEKIT_DISPATCH_FMA: contraction as a -march=native build does it (the same
// attribute otherwise, so that only the contraction differs from the default)
#define SPLINEKIT_KERNEL_V3 \
  __attribute__((target(SPLINEKIT_ISA_V3_LIST), flatten, noinline, optimize("fp-contract=fast")))
#define SPLINEKIT_KERNEL_V4 \
  __attribute__((target(SPLINEKIT_ISA_V4_LIST), flatten, noinline, optimize("fp-contract=fast")))
#else
#define SPLINEKIT_KERNEL_V3 \
  __attribute__((target(SPLINEKIT_ISA_V3_LIST), flatten, noinline, optimize("fp-contract=off")))
#define SPLINEKIT_KERNEL_V4 \
  __attribute__((target(SPLINEKIT_ISA_V4_LIST), flatten, noinline, optimize("fp-contract=off")))
#endif
#else
#define SPLINEKIT_TARGET_V3
#define SPLINEKIT_TARGET_V4
#endif

// Around the code the wrappers inline (the kernel files): Clang decides contraction when it
// parses an expression (-ffp-contract=on by default: a * b + c in one expression fuses where
// the function's target has FMA), so these files are parsed with it off where the dispatch
// is on; the baseline has no FMA, so its results do not change. GCC decides per function
// (the wrappers' optimize attribute).
#if defined(SPLINEKIT_DISPATCH) && defined(__clang__) && !defined(SPLINEKIT_DISPATCH_FMA)
#define SPLINEKIT_CLANG_NO_CONTRACT 1  // the kernel files: #pragma clang fp contract(off)
#endif

// SPLINEKIT_DISPATCH_FMA (defined by the user, for the whole program: it changes inline
// functions, so every translation unit must agree): the v3 and v4 wrappers contract
// multiply-adds (FMA) as the build contracts the rest of its code. Then the levels no longer
// give the same bits: a dispatched result differs from the baseline's (and a batch result from
// the point-by-point one) by the rounding of the skipped products, bounded in
// docs/dispatch.md ("FMA"); splinekit::dispatch_fma() reports it.
#if defined(SPLINEKIT_DISPATCH) && defined(SPLINEKIT_DISPATCH_FMA)
#define SPLINEKIT_FMA_ACTIVE 1
#endif

// The kernels of a level exist in this build: SPLINEKIT_HAVE_V3, SPLINEKIT_HAVE_V4.
#if defined(SPLINEKIT_DISPATCH) || SPLINEKIT_NATIVE_ISA >= 1
#define SPLINEKIT_HAVE_V3 1
#endif
#if defined(SPLINEKIT_DISPATCH) || SPLINEKIT_NATIVE_ISA >= 2
#define SPLINEKIT_HAVE_V4 1
#endif

namespace splinekit::detail {

[[nodiscard]] constexpr std::string_view isa_name(isa level) noexcept {
  switch (level) {
    case isa::v3:
      return "v3";
    case isa::v4:
      return "v4";
    default:
      return "baseline";
  }
}

/// The highest level this CPU (and its operating system: cpuid and xgetbv, as libgcc's
/// __builtin_cpu_supports checks them) runs, detected once.
[[nodiscard]] inline isa cpu_isa() noexcept {
#if (defined(__x86_64__) || defined(__amd64__)) && (defined(__GNUC__) || defined(__clang__))
  static const isa level = [] {
    __builtin_cpu_init();
    const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                    __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
    const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                    __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                    __builtin_cpu_supports("avx512vl");
    return v4 ? isa::v4 : v3 ? isa::v3 : isa::baseline;
  }();
  return level;
#else
  return isa::baseline;
#endif
}

[[nodiscard]] inline bool isa_supported(isa level) noexcept {
#if defined(SPLINEKIT_DISPATCH)
  return static_cast<int>(level) <= static_cast<int>(cpu_isa());
#else
  return static_cast<int>(level) == SPLINEKIT_NATIVE_ISA;
#endif
}

/// The level SPLINEKIT_ISA names, if it names one this build and CPU have; else the
/// highest available.
[[nodiscard]] inline isa initial_isa() noexcept {
#if defined(SPLINEKIT_DISPATCH)
  isa level = cpu_isa();
  if (const char* env = std::getenv("SPLINEKIT_ISA")) {
    const std::string_view v(env);
    for (const isa l : {isa::baseline, isa::v3, isa::v4})
      if (v == isa_name(l) && isa_supported(l)) level = l;
  }
  return level;
#else
  return static_cast<isa>(SPLINEKIT_NATIVE_ISA);
#endif
}

/// The active level (-1 until first used).
[[nodiscard]] inline std::atomic<int>& isa_slot() noexcept {
  static std::atomic<int> slot{-1};
  return slot;
}

[[nodiscard]] inline isa active_isa() noexcept {
  int v = isa_slot().load(std::memory_order_relaxed);
  if (v < 0) {
    int expected = -1;
    const int init = static_cast<int>(initial_isa());
    v = isa_slot().compare_exchange_strong(expected, init, std::memory_order_relaxed) ? init
                                                                                      : expected;
  }
  return static_cast<isa>(v);
}

inline isa set_isa(isa level) {
  if (!isa_supported(level)) {
    std::string msg = "set_isa(";
    msg += isa_name(level);
    msg += "): not available (this build and CPU run ";
    msg += isa_name(isa::baseline);
#if defined(SPLINEKIT_DISPATCH)
    for (const isa l : {isa::v3, isa::v4})
      if (isa_supported(l)) (msg += ", ") += isa_name(l);
#else
    msg = msg.substr(0, msg.size() - isa_name(isa::baseline).size());
    msg += isa_name(static_cast<isa>(SPLINEKIT_NATIVE_ISA));
    msg += " only: the compiler's flags fix the level";
#endif
    msg += ")";
    throw invalid_input(msg);
  }
  const isa old = active_isa();
  isa_slot().store(static_cast<int>(level), std::memory_order_relaxed);
  return old;
}

/// Runs f() compiled for the active level: f (a lambda over a kernel's loops, which must
/// not throw) is inlined with everything it calls into one wrapper per level (flatten), as
/// the entry points of the batch kernels are. For loops the compiler vectorizes by itself
/// (the construction and solve loops of pchip, hermite_ppoly, the banded and tridiagonal
/// solves): the same source, the same operations in the same order at every level, no
/// contraction, so the same bits.
#if defined(SPLINEKIT_DISPATCH)
template <class F>
SPLINEKIT_KERNEL_V3 decltype(auto) isa_invoke_v3(F& f) {
  return f();
}
template <class F>
SPLINEKIT_KERNEL_V4 decltype(auto) isa_invoke_v4(F& f) {
  return f();
}
#endif
template <class F>
decltype(auto) isa_invoke(F&& f) {
#if defined(SPLINEKIT_DISPATCH)
  switch (active_isa()) {
    case isa::v4:
      return isa_invoke_v4(f);
    case isa::v3:
      return isa_invoke_v3(f);
    default:
      break;
  }
#endif
  return f();
}

}  // namespace splinekit::detail
