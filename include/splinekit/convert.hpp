// SPDX-License-Identifier: MIT
#pragma once
// Exact conversions between the forms: ppoly <-> Bézier segments (power <-> Bernstein basis,
// each segment mapped to [0, 1]), ppoly -> B-spline (knots whose multiplicities follow the
// continuity at each breakpoint, control points by blossoming) and B-spline -> ppoly.
// Exact for exact Real; to rounding in floating point.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit {

namespace detail {

/// Taylor coefficients at the segment's right end x_{k+1} of segment k, for all orders r and
/// columns: out[r * dim + c] = sum_{j >= r} C(j, r) a_j h^{j - r}.
template <scalar Real>
void right_end_taylor(const ppoly<Real>& pp, std::size_t k, std::span<Real> out) {
  const std::size_t ord = pp.order(), dim = pp.dim();
  const auto bx = pp.breakpoints();
  const Real h = bx[k + 1] - bx[k];
  for (std::size_t c = 0; c < dim; ++c) {
    // Repeated synthetic division (Horner's shift) by (s - h): exact and O(order^2).
    std::vector<Real> a(ord);
    for (std::size_t j = 0; j < ord; ++j) a[j] = pp.coefficient(k, j, c);
    for (std::size_t r = 0; r < ord; ++r)
      for (std::size_t j = ord - 1; j > r; --j) a[j - 1] += h * a[j];
    for (std::size_t r = 0; r < ord; ++r) out[r * dim + c] = a[r];
  }
}

}  // namespace detail

/// The piecewise polynomial of contiguous Bézier segments (Bernstein to power basis).
///
/// Exact for exact Real. O(segments order^2 dim).
/// @param segments  at least one; each interval lo < hi, each next one starting where the last
///        ends (exactly), each with the same number (>= 1) of points of `dim` finite values
/// @throws invalid_input  a rule above is broken (the message names the segment)
template <scalar Real>
[[nodiscard]] ppoly<Real> to_ppoly(const std::vector<bezier_piece<Real>>& segments) {
  if (segments.empty()) throw invalid_input("to_ppoly: no Bézier segments given");
  const std::size_t dim = segments[0].dim;
  detail::require_dim(dim, "segments[0] control points");
  const std::size_t vals = segments[0].control_points.size();
  if (vals == 0 || vals % dim != 0)
    throw invalid_input(detail::cat("to_ppoly: segments[0] has ", vals,
                                    " control values, not a positive multiple of dim = ", dim));
  const std::size_t ord = vals / dim, p = ord - 1;
  std::vector<Real> bx{segments[0].range.lo};
  bx.reserve(segments.size() + 1);
  detail::uninit_vector<Real> coef(segments.size() * ord * dim);  // every value written below
  const auto binom = detail::binomial_row<Real>(p);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& iv = segments[k].range;
    const auto& cp = segments[k].control_points;
    if (segments[k].dim != dim)
      throw invalid_input(detail::cat("to_ppoly: segments[", k, "] has dim = ", segments[k].dim,
                                      ", but segments[0] has dim = ", dim));
    if (segments[k].is_rational())
      throw invalid_input(detail::cat("to_ppoly: segments[", k,
                                      "] is rational (it has weights); a piecewise polynomial "
                                      "cannot hold it"));
    if (cp.size() != vals)
      throw invalid_input(detail::cat("to_ppoly: segments[", k, "] has ", cp.size(),
                                      " control values, but segments[0] has ", vals));
    if (k > 0 && !(iv.lo == segments[k - 1].range.hi))
      throw invalid_input(detail::cat("to_ppoly: segments[", k, "] starts at ", iv.lo,
                                      " but segments[", k - 1, "] ends at ",
                                      segments[k - 1].range.hi, "; segments must be contiguous"));
    if (!(iv.lo < iv.hi))
      throw invalid_input(detail::cat("to_ppoly: segments[", k, "] has the interval [", iv.lo, ", ",
                                      iv.hi, "]; it must have lo < hi"));
    detail::require_finite_points(std::span<const Real>(cp), dim,
                                  detail::cat("segments[", k, "] control points"));
    bx.push_back(iv.hi);
    const Real h = iv.hi - iv.lo;
    for (std::size_t c = 0; c < dim; ++c) {
      Real hj(1);
      for (std::size_t j = 0; j <= p; ++j) {
        // b_j = C(p, j) sum_{i <= j} (-1)^{j-i} C(j, i) P_i; a_j = b_j / h^j
        Real sum(0), cji(1);  // C(j, i), i = 0..j
        for (std::size_t i = 0; i <= j; ++i) {
          const Real term = cji * cp[i * dim + c];
          sum = ((j - i) % 2 == 0) ? sum + term : sum - term;
          cji = cji * detail::from_int<Real>(j - i) / detail::from_int<Real>(i + 1);
        }
        coef[(k * ord + j) * dim + c] = binom[j] * sum / hj;
        hj *= h;
      }
    }
  }
  return ppoly<Real>(std::move(bx), std::move(coef), ord, dim);
}

/// A Bézier curve as a one-segment ppoly on [0, 1]. Exact for exact Real.
template <scalar Real>
[[nodiscard]] ppoly<Real> to_ppoly(const bezier<Real>& b) {
  return to_ppoly(b.bezier_segments());
}

/// A B-spline as a piecewise polynomial with one segment per non-empty knot span of its domain
/// (through bspline::bezier_segments()). Exact for exact Real. O(n p^2 dim).
template <scalar Real>
[[nodiscard]] ppoly<Real> to_ppoly(const bspline<Real>& s) {
  return to_ppoly(s.bezier_segments());
}

/// A piecewise polynomial is its own piecewise polynomial (a copy), so that to_ppoly(s) works
/// on every form (docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] ppoly<Real> to_ppoly(const ppoly<Real>& p) {
  return p;
}

/// A B-spline is its own B-spline (a copy), so that to_bspline(s) works on every form.
template <scalar Real>
[[nodiscard]] bspline<Real> to_bspline(const bspline<Real>& b) {
  return b;
}

/// Which knots to_bspline gives the B-spline.
enum class bspline_knots {
  minimal,  ///< multiplicity p - r at a breakpoint where the pieces agree in derivatives
            ///< 0..r (within the tolerance): the fewest knots that represent the data
  bezier    ///< every interior breakpoint p times (p + 1 where the values jump): C0 form,
            ///< whose control points are the Bézier segments' points
};

/// The default relative tolerance of to_bspline: 0 for exact types (exact comparisons), and
/// 4096 ulps for floating point (rounding of spline construction, with room for conditioning).
template <scalar Real>
[[nodiscard]] Real default_conversion_tolerance() {
  if constexpr (std::floating_point<Real>) {
    return Real(4096) * std::numeric_limits<Real>::epsilon();
  } else {
    return Real(0);
  }
}

/// A piecewise polynomial of degree p as a clamped B-spline of degree p on the same domain.
///
/// At each interior breakpoint the left and right pieces are compared in their Taylor
/// coefficients at the breakpoint: if derivatives 0..r-1 agree, the knot gets multiplicity
/// p + 1 - r (with `bspline_knots::minimal`; 0 drops it: the pieces are one polynomial), else
/// p + 1 (a jump). Control points are blossoms of the pieces (Ramshaw), so the B-spline equals
/// the ppoly exactly for exact Real with tolerance 0, and to rounding otherwise.
/// "Agree" means |L_r - R_r| h^r <= tolerance * V, h the longer of the two spans and V the
/// largest |a_j| h^j of the two pieces: the jump measured in the data's own scale.
/// O(segments p^2 dim).
/// @param knots      minimal (default) or bezier (C0 form)
/// @param tolerance  relative, finite and >= 0 (default: default_conversion_tolerance)
/// @throws invalid_input  a negative or non-finite tolerance
///
///     auto b = splinekit::to_bspline(splinekit::natural_cubic_spline<double>(x, y));
///     // simple interior knots: a C2 cubic B-spline
///
/// Reference: Ramshaw, "Blossoms are polar forms", CAGD 6 (1989); de Boor, "A Practical Guide to
/// Splines", ch. IX (the B-form of a pp function).
template <scalar Real>
[[nodiscard]] bspline<Real> to_bspline(const ppoly<Real>& pp,
                                       bspline_knots knots = bspline_knots::minimal,
                                       Real tolerance = default_conversion_tolerance<Real>()) {
  if (!detail::is_finite(tolerance) || !(tolerance >= Real(0)))
    throw invalid_input(
        detail::cat("to_bspline: tolerance = ", tolerance, " must be finite and >= 0"));
  const std::size_t ord = pp.order(), dim = pp.dim(), p = ord - 1, nseg = pp.segments();
  const auto bx = pp.breakpoints();
  std::vector<Real> t;
  t.reserve((nseg + 1) * ord);
  for (std::size_t i = 0; i < ord; ++i) t.push_back(bx[0]);
  std::vector<Real> left(ord * dim);
  for (std::size_t k = 1; k < nseg; ++k) {
    // r: how many leading derivative orders agree at bx[k].
    detail::right_end_taylor(pp, k - 1, std::span<Real>(left));
    const Real hl = bx[k] - bx[k - 1], hr = bx[k + 1] - bx[k];
    const Real h = hl > hr ? hl : hr;
    Real scale(0);
    {
      Real pl(1), pr(1);
      for (std::size_t j = 0; j < ord; ++j) {
        for (std::size_t c = 0; c < dim; ++c) {
          scale = std::max(scale, detail::abs_value(pp.coefficient(k - 1, j, c)) * pl);
          scale = std::max(scale, detail::abs_value(pp.coefficient(k, j, c)) * pr);
        }
        pl *= hl;
        pr *= hr;
      }
    }
    // The C0 form only needs to know whether the values agree.
    const std::size_t max_r = knots == bspline_knots::bezier ? 1 : ord;
    std::size_t r = 0;
    Real hpow(1);
    for (; r < max_r; ++r) {
      bool agree = true;
      for (std::size_t c = 0; c < dim && agree; ++c)
        agree = detail::abs_value(left[r * dim + c] - pp.coefficient(k, r, c)) * hpow <=
                tolerance * scale;
      if (!agree) break;
      hpow *= h;
    }
    const std::size_t mult = knots == bspline_knots::bezier ? (r >= 1 ? p : p + 1) : p + 1 - r;
    for (std::size_t i = 0; i < mult; ++i) t.push_back(bx[k]);
  }
  for (std::size_t i = 0; i < ord; ++i) t.push_back(bx[nseg]);

  // Control point i is the blossom of a piece valid on [t_i, t_{i+p+1}] at t_{i+1..i+p}.
  const std::size_t ncp = t.size() - ord;
  std::vector<Real> cp(ncp * dim);
  std::vector<Real> e(ord), binom = detail::binomial_row<Real>(p);
  for (std::size_t i = 0; i < ncp; ++i) {
    std::size_t k;
    if (p == 0) {
      k = pp.find_segment(t[i]);
    } else {
      const Real v = t[i + (p + 1) / 2];
      k = pp.find_segment(v);
      if (k > 0 && bx[k] == v && !(t[i + p + 1] > v)) --k;  // the span right of v is outside
    }
    const Real x0 = bx[k];
    std::fill(e.begin(), e.end(), Real(0));
    e[0] = Real(1);
    for (std::size_t l = 1; l <= p; ++l) {  // elementary symmetric polynomials of z_l
      const Real z = t[i + l] - x0;
      for (std::size_t j = l; j >= 1; --j) e[j] += z * e[j - 1];
    }
    for (std::size_t c = 0; c < dim; ++c) {
      Real v(0);
      for (std::size_t j = 0; j <= p; ++j) v += pp.coefficient(k, j, c) * e[j] / binom[j];
      cp[i * dim + c] = v;
    }
  }
  return bspline<Real>(static_cast<int>(p), std::move(t), std::move(cp), dim);
}

/// A Hermite spline as a B-spline: to_bspline(to_ppoly(h)) (cubic; double knots where the
/// incoming and outgoing tangents differ).
template <scalar Real>
[[nodiscard]] bspline<Real> to_bspline(const hermite_spline<Real>& h,
                                       bspline_knots knots = bspline_knots::minimal,
                                       Real tolerance = default_conversion_tolerance<Real>()) {
  return to_bspline(to_ppoly(h), knots, tolerance);
}

}  // namespace splinekit
