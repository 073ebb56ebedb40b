// SPDX-License-Identifier: MIT
#pragma once
// The tensor-product algorithms behind bspline_surface and nurbs_surface (surface.hpp): the
// point and the partial derivatives of a B-spline surface (The NURBS Book, A3.5 and A3.6),
// and the quotient rule that turns the homogeneous derivatives into those of the rational
// surface (A4.4). Not API.

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/knots.hpp>
#include <vector>

namespace splinekit::detail {

/// The control net of a tensor-product surface: nu x nv points of dim values, point (i, j)
/// at [(i * nv + j) * dim, ... + dim) (rows along u, each row a list along v).
template <class Real>
struct surface_net {
  std::span<const Real> points;
  std::size_t nu;
  std::size_t nv;
  std::size_t dim;
  [[nodiscard]] const Real* at(std::size_t i, std::size_t j) const {
    return points.data() + (i * nv + j) * dim;
  }
};

/// Validates a net against its knot vectors: nu = U.count(), nv = V.count(), the flat array
/// holds nu * nv * dim finite values. Names the first bad value.
template <scalar Real>
void require_surface_net(const knot_vector<Real>& U, const knot_vector<Real>& V,
                         std::span<const Real> points, std::size_t dim) {
  require_dim(dim, "control_points");
  const std::size_t nu = U.count();
  const std::size_t nv = V.count();
  if (points.size() != nu * nv * dim)
    throw invalid_input(cat("control_points has ", points.size(), " values; the knot vectors (",
                            U.size(), " knots of degree ", U.degree(), " along u, ", V.size(),
                            " knots of degree ", V.degree(), " along v) need ", nu, " x ", nv,
                            " points of dim ", dim, " = ", nu * nv * dim, " values"));
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!is_finite(points[k])) {
      const std::size_t p = k / dim;
      throw invalid_input(cat("control_points[", p / nv, "][", p % nv, "][", k % dim,
                              "] = ", points[k], " is not finite"));
    }
}

/// S(u, v) into out[0..dim): the p + 1 by q + 1 active points weighted by the basis
/// functions along each direction, v first (A3.5). `work` is resized as needed.
template <scalar Real>
void surface_point(const knot_vector<Real>& U, const knot_vector<Real>& V, surface_net<Real> net,
                   const Real& u, const Real& v, std::span<Real> out, std::vector<Real>& work) {
  const auto p = static_cast<std::size_t>(U.degree());
  const auto q = static_cast<std::size_t>(V.degree());
  const std::size_t su = U.find_span(u);
  const std::size_t sv = V.find_span(v);
  const std::size_t d = net.dim;
  work.resize(p + 1 + q + 1 + d);
  std::span<Real> nu(work.data(), p + 1);
  std::span<Real> nv(work.data() + p + 1, q + 1);
  std::span<Real> row(work.data() + p + 1 + q + 1, d);
  basis_functions(U, su, u, nu);
  basis_functions(V, sv, v, nv);
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(d), Real(0));
  for (std::size_t k = 0; k <= p; ++k) {
    std::fill(row.begin(), row.end(), Real(0));
    for (std::size_t l = 0; l <= q; ++l) {
      const Real* pt = net.at(su - p + k, sv - q + l);
      for (std::size_t c = 0; c < d; ++c) row[c] += nv[l] * pt[c];
    }
    for (std::size_t c = 0; c < d; ++c) out[c] += nu[k] * row[c];
  }
}

/// All partial derivatives d^(k+l) S / du^k dv^l with k <= nu_max, l <= nv_max into
/// out[(k * (nv_max + 1) + l) * dim + c] (A3.6, without the k + l <= n restriction). Orders
/// above a degree are zero.
template <scalar Real>
void surface_derivatives(const knot_vector<Real>& U, const knot_vector<Real>& V,
                         surface_net<Real> net, const Real& u, const Real& v, std::size_t nu_max,
                         std::size_t nv_max, std::span<Real> out) {
  const auto p = static_cast<std::size_t>(U.degree());
  const auto q = static_cast<std::size_t>(V.degree());
  const std::size_t d = net.dim;
  const std::size_t du = std::min(nu_max, p);
  const std::size_t dv = std::min(nv_max, q);
  std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>((nu_max + 1) * (nv_max + 1) * d),
            Real(0));
  const std::size_t su = U.find_span(u);
  const std::size_t sv = V.find_span(v);
  std::vector<Real> bu((du + 1) * (p + 1));
  std::vector<Real> bv((dv + 1) * (q + 1));
  basis_derivatives(U, su, u, static_cast<int>(du), std::span<Real>(bu));
  basis_derivatives(V, sv, v, static_cast<int>(dv), std::span<Real>(bv));
  std::vector<Real> temp((q + 1) * d);
  for (std::size_t k = 0; k <= du; ++k) {
    // temp[s] = sum_r d^k N_r(u) P_{su-p+r, sv-q+s}
    std::fill(temp.begin(), temp.end(), Real(0));
    for (std::size_t s = 0; s <= q; ++s)
      for (std::size_t r = 0; r <= p; ++r) {
        const Real* pt = net.at(su - p + r, sv - q + s);
        const Real b = bu[k * (p + 1) + r];
        for (std::size_t c = 0; c < d; ++c) temp[s * d + c] += b * pt[c];
      }
    for (std::size_t l = 0; l <= dv; ++l) {
      Real* o = out.data() + (k * (nv_max + 1) + l) * d;
      for (std::size_t s = 0; s <= q; ++s) {
        const Real b = bv[l * (q + 1) + s];
        for (std::size_t c = 0; c < d; ++c) o[c] += b * temp[s * d + c];
      }
    }
  }
}

/// The partial derivatives of the rational surface S = A / w from those of the homogeneous
/// surface (A, w) (dim + 1 values each, layout as surface_derivatives): A4.4,
/// S_kl = (A_kl - sum_{j=1..l} C(l,j) w_0j S_k,l-j - sum_{i=1..k} C(k,i) [w_i0 S_k-i,l
///        + sum_{j=1..l} C(l,j) w_ij S_k-i,l-j]) / w_00.
/// @throws numerical_error  when w_00 <= 0 (extrapolated too far from the domain)
template <scalar Real>
void rational_surface_derivatives(std::span<const Real> hom, std::size_t nu_max, std::size_t nv_max,
                                  std::size_t dim, const Real& u, const Real& v,
                                  std::span<Real> out) {
  const std::size_t h = dim + 1;
  const std::size_t nl = nv_max + 1;
  const auto A = [&](std::size_t k, std::size_t l) { return hom.data() + (k * nl + l) * h; };
  const auto w = [&](std::size_t k, std::size_t l) { return hom[(k * nl + l) * h + dim]; };
  const auto S = [&](std::size_t k, std::size_t l) { return out.data() + (k * nl + l) * dim; };
  const Real w00 = w(0, 0);
  if (!(w00 > Real(0)))
    throw numerical_error(cat("the weight sum at (u, v) = (", u, ", ", v, ") is ", w00,
                              " (extrapolated too far from the domain)"));
  const auto binom = [](std::size_t n, std::size_t k) {
    Real r(1);
    for (std::size_t i = 1; i <= k; ++i) r = r * from_int<Real>(n - k + i) / from_int<Real>(i);
    return r;
  };
  std::vector<Real> acc(dim);
  for (std::size_t k = 0; k <= nu_max; ++k)
    for (std::size_t l = 0; l <= nv_max; ++l) {
      const Real* a = A(k, l);
      for (std::size_t c = 0; c < dim; ++c) acc[c] = a[c];
      for (std::size_t j = 1; j <= l; ++j) {
        const Real f = binom(l, j) * w(0, j);
        const Real* s = S(k, l - j);
        for (std::size_t c = 0; c < dim; ++c) acc[c] -= f * s[c];
      }
      for (std::size_t i = 1; i <= k; ++i) {
        const Real bi = binom(k, i);
        const Real f = bi * w(i, 0);
        const Real* s = S(k - i, l);
        for (std::size_t c = 0; c < dim; ++c) acc[c] -= f * s[c];
        for (std::size_t j = 1; j <= l; ++j) {
          const Real g = bi * binom(l, j) * w(i, j);
          const Real* t = S(k - i, l - j);
          for (std::size_t c = 0; c < dim; ++c) acc[c] -= g * t[c];
        }
      }
      Real* o = S(k, l);
      for (std::size_t c = 0; c < dim; ++c) o[c] = acc[c] / w00;
    }
}

}  // namespace splinekit::detail
