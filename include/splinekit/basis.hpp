// SPDX-License-Identifier: MIT
#pragma once
// B-spline basis functions: the single function B_{i,p}(u) by the Cox–de Boor recursion
// exactly as the scope text writes it, the efficient form that computes all non-zero
// functions at u and their derivatives, and B_{i,p} as an exact piecewise polynomial.
//
// Notation: splinekit speaks of the degree p. The scope text (and many lecture notes) write
// B_{i,d} with d the *order*, d = p + 1: their B_{i,2} is our degree-1 function basis(i, 1).

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

namespace detail {

inline void check_basis_index(std::size_t knot_count, int degree, std::size_t i) {
  if (degree < 0) throw invalid_input(cat("degree = ", degree, " must be >= 0"));
  const auto need = static_cast<std::size_t>(degree) + 2;
  if (knot_count < need)
    throw invalid_input(
        cat("degree ", degree, " needs at least ", need, " knots, got ", knot_count));
  const std::size_t count = knot_count - static_cast<std::size_t>(degree) - 1;
  if (i >= count)
    throw invalid_input(cat("basis index ", i, " is out of range: ", knot_count,
                            " knots of degree ", degree, " give functions 0..", count - 1));
}

template <scalar Real>
[[nodiscard]] Real cox_de_boor(std::span<const Real> t, int p, std::size_t i, const Real& u,
                               std::size_t interval) {
  // B_{i,0} is the indicator of the knot interval knot_interval() assigns to u.
  if (p == 0) return i == interval ? Real(1) : Real(0);
  const auto q = static_cast<std::size_t>(p);
  Real value(0);
  // 0/0 := 0: a term whose knot difference is zero multiplies a function that is zero.
  const Real left_den = t[i + q] - t[i];
  if (left_den != Real(0)) value += (u - t[i]) / left_den * cox_de_boor(t, p - 1, i, u, interval);
  const Real right_den = t[i + q + 1] - t[i + 1];
  if (right_den != Real(0))
    value += (t[i + q + 1] - u) / right_den * cox_de_boor(t, p - 1, i + 1, u, interval);
  return value;
}

}  // namespace detail

/// B_{i,p}(u) by the Cox–de Boor recursion on the raw knot sequence t (the scope text's
/// formula with order d = p + 1), with 0/0 := 0 and the spans of knot_interval(). The first
/// denominator is t_{i+p} - t_i = u_{i+d-1} - u_i as in the standard recursion and in the
/// scope text's own worked solution; its printed formula's u_{i+d} - u_i is a typo. Spans are
/// half-open [t_k, t_{k+1}) except at the right end of the domain t_n, where the curve's span
/// to the left is used, and at t_m, the end of the sequence. Any finite non-decreasing t is
/// accepted, even with multiplicities above p + 1 (then functions over the repeated knot are
/// identically 0). Exponential in p: for curves use basis_functions(). Exact for exact Real.
/// @throws invalid_input  for a decreasing or non-finite t, a bad degree or index.
///
///     std::vector<double> t{0, 1, 2, 3, 4};
///     double b = splinekit::basis(std::span<const double>(t), 1, 0, 0.5);  // 0.5
template <scalar Real>
[[nodiscard]] Real basis(std::span<const Real> knots, int degree, std::size_t index,
                         const Real& u) {
  detail::require_non_decreasing(knots, "knots");
  detail::check_basis_index(knots.size(), degree, index);
  if (!detail::is_finite(u)) throw out_of_domain(detail::cat("u = ", u, " is not finite"));
  return detail::cox_de_boor(knots, degree, index, u, knot_interval(knots, degree, u));
}

/// The values (or k-th derivatives) of all m - p basis functions B_{0,p}, ..., B_{m-p-1,p} of
/// a raw knot sequence t_0..t_m at u: out[i] = d^k/du^k B_{i,p}(u). Any finite non-decreasing
/// t is accepted, as for basis(). The span is knot_interval()'s, the curve's: inside the
/// domain, sum_i P_i out[i] is the k-th derivative of the B-spline curve at u, t_n included.
/// Zero outside [t_0, t_m] and for k > p. Computed bottom-up by the Cox–de Boor recursion
/// on the p + 1 functions that can be non-zero (0/0 := 0), then, for k > 0, by
/// B'_{i,q} = q (B_{i,q-1} / (t_{i+q} - t_i) - B_{i+1,q-1} / (t_{i+q+1} - t_{i+1})).
/// No power form is involved, so knots far from zero lose nothing. Exact for exact Real.
/// O(p^2) after the O(log m) span lookup.
/// @throws invalid_input  for a decreasing or non-finite t, a bad degree or a negative k.
/// @throws out_of_domain  for a non-finite u.
///
///     std::vector<double> t{0, 0, 0, 1, 1, 1};
///     auto b = splinekit::basis_values(std::span<const double>(t), 2, 0.5);  // {.25, .5, .25}
template <scalar Real>
[[nodiscard]] std::vector<Real> basis_values(std::span<const Real> knots, int degree, const Real& u,
                                             int derivative = 0) {
  detail::require_non_decreasing(knots, "knots");
  detail::check_basis_index(knots.size(), degree, 0);
  if (derivative < 0)
    throw invalid_input(detail::cat("derivative order ", derivative, " must be >= 0"));
  if (!detail::is_finite(u)) throw out_of_domain(detail::cat("u = ", u, " is not finite"));
  const auto p = static_cast<std::size_t>(degree);
  const std::size_t count = knots.size() - p - 1;
  std::vector<Real> out(count, Real(0));
  const std::size_t k = knot_interval(knots, degree, u);
  const auto order = static_cast<std::size_t>(derivative);
  if (k == static_cast<std::size_t>(-1) || order > p) return out;
  const std::span<const Real> t = knots;
  // b[j] holds B_{k-q+j,q} (j = 0..q) while q rises; indices below 0 or above m - q - 1 name
  // functions that do not exist and stay 0.
  std::vector<Real> b(p + 1, Real(0)), next(p + 1, Real(0));
  b[0] = Real(1);
  const auto exists = [&](std::size_t q, std::size_t j) {  // B_{k-q+j,q} is a function of t
    return k + j >= q && k + j + 1 < t.size();
  };
  for (std::size_t q = 1; q <= p; ++q) {
    const bool values = q + order <= p;  // value recursion, then derivative recursion
    for (std::size_t j = 0; j <= q; ++j) {
      next[j] = Real(0);
      if (!exists(q, j)) continue;
      const std::size_t i = k + j - q;
      // B_{i,q-1} is b[j - 1], B_{i+1,q-1} is b[j] (in the previous level's numbering).
      if (j >= 1) {
        const Real den = t[i + q] - t[i];
        if (den != Real(0))
          next[j] +=
              values ? (u - t[i]) / den * b[j - 1] : detail::from_int<Real>(q) * b[j - 1] / den;
      }
      if (j < q) {
        const Real den = t[i + q + 1] - t[i + 1];
        if (den != Real(0))
          next[j] +=
              values ? (t[i + q + 1] - u) / den * b[j] : -(detail::from_int<Real>(q) * b[j] / den);
      }
    }
    std::swap(b, next);
  }
  for (std::size_t j = 0; j <= p; ++j)
    if (k + j >= p && k + j - p < count) out[k + j - p] = b[j];
  return out;
}

/// All p + 1 basis functions that can be non-zero on span k = t.find_span(u):
/// out[j] = B_{k-p+j,p}(u). Partition of unity holds exactly in exact arithmetic.
/// O(p^2), no allocation when `out` has p + 1 entries. (The NURBS Book, A2.2.)
template <scalar Real>
void basis_functions(const knot_vector<Real>& t, std::size_t span, const Real& u,
                     std::span<Real> out) {
  const auto p = static_cast<std::size_t>(t.degree());
  out[0] = Real(1);
  // left[j] = u - t[span+1-j], right[j] = t[span+j] - u, kept on the stack for small p.
  constexpr std::size_t small = 16;
  Real left_s[small + 1], right_s[small + 1];
  std::vector<Real> left_v, right_v;
  Real* left = left_s;
  Real* right = right_s;
  if (p > small) {
    left_v.resize(p + 1);
    right_v.resize(p + 1);
    left = left_v.data();
    right = right_v.data();
  }
  for (std::size_t j = 1; j <= p; ++j) {
    left[j] = u - t[span + 1 - j];
    right[j] = t[span + j] - u;
    Real saved(0);
    for (std::size_t r = 0; r < j; ++r) {
      const Real temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

/// The non-zero basis functions on span `span` and their derivatives up to order n:
/// ders[k * (p + 1) + j] = d^k/du^k B_{span-p+j,p}(u), k = 0..n (zero for k > p).
/// `ders` must hold (n + 1) * (p + 1) values. (The NURBS Book, A2.3.)
template <scalar Real>
void basis_derivatives(const knot_vector<Real>& t, std::size_t span, const Real& u, int n,
                       std::span<Real> ders) {
  const auto p = static_cast<std::size_t>(t.degree());
  const auto nd = static_cast<std::size_t>(n);
  const std::size_t w = p + 1;
  // Scratch: ndu (w x w), left, right (w each), a (2 x w), zeroed. On the stack for floating
  // point up to degree 16 (this runs once per span when a batch evaluator is built and once
  // per row of an interpolation system: four heap allocations a call were most of its time).
  constexpr std::size_t small = 17;  // w <= small
  const std::size_t need = w * w + 4 * w;
  std::array<Real, std::is_floating_point_v<Real> ? small * small + 4 * small : 1> stack_buf;
  std::vector<Real> heap_buf;
  Real* ndu = stack_buf.data();
  if (!std::is_floating_point_v<Real> || w > small) {
    heap_buf.assign(need, Real(0));
    ndu = heap_buf.data();
  } else {
    std::fill(ndu, ndu + need, Real(0));
  }
  Real* const left = ndu + w * w;
  Real* const right = left + w;
  Real* const a = right + w;
  ndu[0] = Real(1);
  for (std::size_t j = 1; j <= p; ++j) {
    left[j] = u - t[span + 1 - j];
    right[j] = t[span + j] - u;
    Real saved(0);
    for (std::size_t r = 0; r < j; ++r) {
      ndu[j * w + r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const Real temp = ndu[r * w + j - 1] / ndu[j * w + r];
      ndu[r * w + j] = saved + right[r + 1] * temp;  // upper triangle: basis values
      saved = left[j - r] * temp;
    }
    ndu[j * w + j] = saved;
  }
  for (std::size_t j = 0; j <= p; ++j) ders[j] = ndu[j * w + p];
  for (std::size_t k = 1; k <= nd; ++k)
    for (std::size_t j = 0; j <= p; ++j) ders[k * w + j] = Real(0);
  const std::size_t kmax = nd < p ? nd : p;
  for (std::size_t r = 0; r <= p; ++r) {
    std::size_t s1 = 0, s2 = 1;  // rows of a
    a[0] = Real(1);
    for (std::size_t k = 1; k <= kmax; ++k) {
      Real d(0);
      const auto rk = static_cast<long long>(r) - static_cast<long long>(k);
      const std::size_t pk = p - k;
      if (r >= k) {
        a[s2 * w + 0] = a[s1 * w + 0] / ndu[(pk + 1) * w + static_cast<std::size_t>(rk)];
        d = a[s2 * w + 0] * ndu[static_cast<std::size_t>(rk) * w + pk];
      }
      const std::size_t j1 = rk >= -1 ? 1 : static_cast<std::size_t>(-rk);
      const std::size_t j2 =
          (static_cast<long long>(r) - 1 <= static_cast<long long>(pk)) ? k - 1 : p - r;
      for (std::size_t j = j1; j <= j2; ++j) {
        const auto c = static_cast<std::size_t>(rk + static_cast<long long>(j));
        a[s2 * w + j] = (a[s1 * w + j] - a[s1 * w + j - 1]) / ndu[(pk + 1) * w + c];
        d += a[s2 * w + j] * ndu[c * w + pk];
      }
      if (static_cast<long long>(r) <= static_cast<long long>(pk)) {
        a[s2 * w + k] = -a[s1 * w + k - 1] / ndu[(pk + 1) * w + r];
        d += a[s2 * w + k] * ndu[r * w + pk];
      }
      ders[k * w + r] = d;
      std::swap(s1, s2);
    }
  }
  Real factor = detail::from_int<Real>(p);
  for (std::size_t k = 1; k <= kmax; ++k) {
    for (std::size_t j = 0; j <= p; ++j) ders[k * w + j] *= factor;
    factor *= detail::from_int<Real>(p - k);
  }
}

/// One polynomial piece of a basis function: coefficients in ascending powers of u (the
/// global parameter, not a local one) on the knot interval [lo, hi].
///
/// It evaluates itself by Horner's rule at any u (no domain check: the piece is a polynomial
/// everywhere). Exact for exact Real. In floating point, powers of the global u lose digits
/// on knots far from zero; curves and basis values are evaluated by Cox-de Boor
/// (basis_functions) instead: this form is for exact output and for teaching.
template <scalar Real>
struct polynomial_piece {
  Real lo;
  Real hi;
  std::vector<Real> coefficients;  // c0 + c1 u + c2 u^2 + ...

  /// The piece's value at u.
  [[nodiscard]] Real operator()(const Real& u) const { return derivative(u, 0); }
  /// The k-th derivative at u (k >= 0; zero above the degree).
  /// @throws invalid_input  k < 0
  [[nodiscard]] Real derivative(const Real& u, int k = 1) const {
    const std::size_t m = detail::derivative_order(k);
    Real v(0);
    for (std::size_t j = coefficients.size(); j-- > m;) {
      Real f(1);  // j! / (j - m)!
      for (std::size_t q = j; q > j - m; --q) f *= detail::from_int<Real>(q);
      v = v * u + f * coefficients[j];
    }
    return v;
  }
};

/// B_{i,p} as an exact piecewise polynomial: one piece per non-empty knot interval of its
/// support [t_i, t_{i+p+1}], in order. Empty when the function is identically zero (a knot
/// of multiplicity above p + 1 inside the support, as in the scope text's "tripled knot 0"
/// exercise). Computed by the same recursion on polynomials, with 0/0 := 0.
/// @throws invalid_input  for a decreasing or non-finite t, a bad degree or index.
template <scalar Real>
[[nodiscard]] std::vector<polynomial_piece<Real>> basis_polynomial(std::span<const Real> knots,
                                                                   int degree, std::size_t index) {
  detail::require_non_decreasing(knots, "knots");
  detail::check_basis_index(knots.size(), degree, index);
  const auto p = static_cast<std::size_t>(degree);
  std::vector<polynomial_piece<Real>> pieces;
  for (std::size_t k = index; k <= index + p; ++k) {
    if (!(knots[k] < knots[k + 1])) continue;
    // poly[j] holds B_{index+j,q} on [t_k, t_{k+1}) while q rises from 0 to p.
    std::vector<std::vector<Real>> poly(p + 1);
    for (std::size_t j = 0; j <= p; ++j) poly[j] = {Real(index + j == k ? 1 : 0)};
    for (std::size_t q = 1; q <= p; ++q) {
      for (std::size_t j = 0; j + q <= p; ++j) {
        const std::size_t i = index + j;
        std::vector<Real> next(q + 1, Real(0));
        const Real dl = knots[i + q] - knots[i];
        if (dl != Real(0))  // (u - t_i) / dl * B_{i,q-1}
          for (std::size_t c = 0; c < poly[j].size(); ++c) {
            next[c + 1] += poly[j][c] / dl;
            next[c] -= knots[i] * poly[j][c] / dl;
          }
        const Real dr = knots[i + q + 1] - knots[i + 1];
        if (dr != Real(0))  // (t_{i+q+1} - u) / dr * B_{i+1,q-1}
          for (std::size_t c = 0; c < poly[j + 1].size(); ++c) {
            next[c] += knots[i + q + 1] * poly[j + 1][c] / dr;
            next[c + 1] -= poly[j + 1][c] / dr;
          }
        poly[j] = std::move(next);
      }
    }
    std::vector<Real> c = std::move(poly[0]);
    while (c.size() > 1 && c.back() == Real(0)) c.pop_back();
    bool zero = true;
    for (const auto& x : c) zero = zero && x == Real(0);
    if (!zero) pieces.push_back({knots[k], knots[k + 1], std::move(c)});
  }
  return pieces;
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit
