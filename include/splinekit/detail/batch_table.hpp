// SPDX-License-Identifier: MIT
#pragma once
// The segment table of the batch engine (batch.hpp, batch_kernels.hpp): breakpoints + local
// Taylor coefficients in the ppoly layout, an O(1) segment locator, and Horner's rule on one
// segment. Not API.
//
// Locating: the domain [x_0, x_S] is cut into B = S equal buckets; bucket(u) = floor((u - x_0)
// * B / (x_S - x_0)) is monotone in u (IEEE subtraction, multiplication by a positive constant
// and floor are all monotone), so the segment of u, which is the number of interior
// breakpoints <= u, lies between C[b] and C[b + 1], where C[b] counts the interior breakpoints
// whose bucket is below b. A few branch-free compares (or a branch-free bisection when a
// bucket holds many breakpoints) finish the job; the result is exactly what
// std::upper_bound gives. Uniform breakpoints (every bucket holds at most one, in the
// expected place) skip C entirely: two compares.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <splinekit/isa.hpp>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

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

/// Parameters checked and evaluated together (check_block, eval_table_range).
inline constexpr std::size_t batch_block = 2048;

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

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
