// SPDX-License-Identifier: MIT
#pragma once
// O(n) tridiagonal solvers with pivot checks: Thomas' algorithm (LU without pivoting, for the
// diagonally dominant systems of spline construction) and the cyclic variant by
// Sherman–Morrison for periodic splines. Several right-hand sides share one factorization.

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/scalar.hpp>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// True when `pivot` is too small to divide by: exactly zero for exact types; for floating
/// point, not above a few ulps of the row's scale (the sum of the row's magnitudes), where
/// the solution would be dominated by rounding.
template <scalar Real>
[[nodiscard]] bool pivot_too_small(const Real& pivot, const Real& row_scale) {
  if constexpr (std::floating_point<Real>) {
    const Real tiny = Real(4) * std::numeric_limits<Real>::epsilon();
    return !(std::fabs(pivot) > tiny * row_scale);
  } else {
    (void)row_scale;
    return pivot == Real(0);
  }
}

/// The LU factors of a tridiagonal matrix with rows
/// lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] (lower[0] and upper[m-1] unused).
template <scalar Real>
struct tridiagonal_lu {
  std::vector<Real> lower;  // the sub-diagonal, as given
  std::vector<Real> pivot;  // the pivots u_ii
  std::vector<Real> ratio;  // upper[i] / pivot[i]
};

/// The error of a negligible pivot (out of line, so that thomas_row stays small enough to
/// inline into the streaming loops).
template <scalar Real>
[[noreturn]] [[gnu::cold]] [[gnu::noinline]] void throw_small_pivot(std::size_t i, const Real& piv,
                                                                    const Real& diag) {
  throw numerical_error(cat("tridiagonal solve: pivot ", i, " = ", piv,
                            " is negligible against its row (diagonal ", diag, ")"));
}

/// One row of Thomas' elimination: row i of m with entries lower, diag, upper, after the
/// previous row's ratio (upper / pivot; ignored for i = 0). Returns the pivot and writes this
/// row's ratio (0 for the last row). The one place the pivot is checked, so that the
/// streaming solvers (cubic_spline) and tridiagonal_factor round and fail identically.
/// @throws numerical_error  the pivot is zero (exact types) or negligible against its row
template <scalar Real>
[[nodiscard]] inline Real thomas_row(std::size_t i, std::size_t m, const Real& lower,
                                     const Real& diag, const Real& upper, const Real& prev_ratio,
                                     Real& ratio) {
  Real piv = diag;
  if (i > 0) piv -= lower * prev_ratio;
  const Real scale = abs_value(diag) + (i > 0 ? abs_value(lower) : Real(0)) +
                     (i + 1 < m ? abs_value(upper) : Real(0));
  if (pivot_too_small(piv, scale)) throw_small_pivot(i, piv, diag);
  ratio = i + 1 < m ? upper / piv : Real(0);
  return piv;
}

/// Factors the matrix (Thomas' algorithm) in the storage of its three diagonals. O(m).
/// @throws numerical_error  a pivot is zero (exact types) or negligible against its row
template <scalar Real>
[[nodiscard]] tridiagonal_lu<Real> tridiagonal_factor(std::vector<Real> lower,
                                                      std::vector<Real> diag,
                                                      std::vector<Real> upper) {
  const std::size_t m = diag.size();
  tridiagonal_lu<Real> f{std::move(lower), std::move(diag), std::move(upper)};
  for (std::size_t i = 0; i < m; ++i) {
    const Real up = f.ratio[i];  // still the upper entry
    f.pivot[i] = thomas_row(i, m, f.lower[i], Real(f.pivot[i]), up,
                            i > 0 ? f.ratio[i - 1] : Real(0), f.ratio[i]);
  }
  return f;
}

/// Solves in place for `cols` right-hand sides stored row by row: rhs[i * cols + c]. O(m cols).
template <scalar Real>
void tridiagonal_apply(const tridiagonal_lu<Real>& f, std::span<Real> rhs, std::size_t cols) {
  const std::size_t m = f.pivot.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t c = 0; c < cols; ++c) {
      Real v = rhs[i * cols + c];
      if (i > 0) v -= f.lower[i] * rhs[(i - 1) * cols + c];
      rhs[i * cols + c] = v / f.pivot[i];
    }
  for (std::size_t i = m - 1; i-- > 0;)
    for (std::size_t c = 0; c < cols; ++c)
      rhs[i * cols + c] -= f.ratio[i] * rhs[(i + 1) * cols + c];
}

/// Solves the tridiagonal system for `cols` right-hand sides in place. O(m cols).
/// Floating point: compiled for the CPU's level (dispatch.hpp: isa_invoke; the same bits).
template <scalar Real>
void solve_tridiagonal(std::vector<Real> lower, std::vector<Real> diag, std::vector<Real> upper,
                       std::span<Real> rhs, std::size_t cols) {
  const auto run = [&] {
    tridiagonal_apply(tridiagonal_factor(std::move(lower), std::move(diag), std::move(upper)), rhs,
                      cols);
  };
  if constexpr (std::floating_point<Real>)
    isa_invoke(run);
  else
    run();
}

/// Solves the cyclic tridiagonal system (m >= 3) whose row 0 also has lower[0] x[m-1] and whose
/// row m-1 also has upper[m-1] x[0], for `cols` right-hand sides in place, by Sherman–Morrison
/// on the tridiagonal part (Numerical Recipes, 3rd ed., sec. 2.7.2). O(m cols).
/// @throws numerical_error  a negligible pivot or a singular correction
template <scalar Real>
void solve_cyclic_tridiagonal_at(std::vector<Real>& lower, std::vector<Real>& diag,
                                 std::vector<Real>& upper, std::span<Real> rhs, std::size_t cols) {
  const std::size_t m = diag.size();
  const Real alpha = upper[m - 1];  // A[m-1][0]
  const Real beta = lower[0];       // A[0][m-1]
  const Real gamma = -diag[0];
  const Real d0 = diag[0];
  diag[0] -= gamma;
  diag[m - 1] -= alpha * beta / gamma;
  const auto f = tridiagonal_factor(std::move(lower), std::move(diag), std::move(upper));
  tridiagonal_apply(f, rhs, cols);
  std::vector<Real> z(m, Real(0));
  z[0] = gamma;
  z[m - 1] = alpha;
  tridiagonal_apply(f, std::span<Real>(z), 1);
  const Real denom = Real(1) + z[0] + beta * z[m - 1] / gamma;
  if (pivot_too_small(denom, Real(1) + abs_value(z[0]) + abs_value(beta * z[m - 1] / gamma)))
    throw numerical_error(
        cat("cyclic tridiagonal solve: the Sherman-Morrison correction is "
            "singular (1 + v.z = ",
            denom, ", first diagonal ", d0, ")"));
  for (std::size_t c = 0; c < cols; ++c) {
    const Real fact = (rhs[c] + beta * rhs[(m - 1) * cols + c] / gamma) / denom;
    for (std::size_t i = 0; i < m; ++i) rhs[i * cols + c] -= fact * z[i];
  }
}

/// Floating point: compiled for the CPU's level (dispatch.hpp: isa_invoke; the same bits).
template <scalar Real>
void solve_cyclic_tridiagonal(std::vector<Real> lower, std::vector<Real> diag,
                              std::vector<Real> upper, std::span<Real> rhs, std::size_t cols) {
  if constexpr (std::floating_point<Real>)
    isa_invoke([&] { solve_cyclic_tridiagonal_at(lower, diag, upper, rhs, cols); });
  else
    solve_cyclic_tridiagonal_at(lower, diag, upper, rhs, cols);
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
