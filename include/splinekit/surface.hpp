// SPDX-License-Identifier: MIT
#pragma once
// bspline_surface<Real> and nurbs_surface<Real>: tensor-product B-spline and NURBS surfaces
// S(u, v) = sum_i sum_j N_{i,p}(u) N_{j,q}(v) P_ij (NURBS: with weights w_ij, projected).
// The same verbs as the curves (docs/vocabulary.md) with (u, v) for u and a pair of orders
// (ku, kv) for k: s(u, v), s.eval(u, v, out, ku, kv, b), s.derivative(u, v, ku, kv, b),
// s.derivatives(u, v, n, out, b), domain_u(), domain_v(), degree_u(), degree_v(), dim().

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/surface.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit {

namespace detail {

/// The verbs both surface forms share, on top of their own eval(u, v, out, ku, kv, b) and
/// dim() (CRTP, as form_verbs for the curves). Not API.
template <class Form, class Real>
class surface_verbs {
 public:
  /// The point at (u, v): dim() values.
  [[nodiscard]] std::vector<Real> operator()(Real u, Real v, boundary b = boundary::error) const {
    std::vector<Real> out(self().dim());
    self().eval(u, v, std::span<Real>(out), 0, 0, b);
    return out;
  }
  /// The partial derivative d^(ku+kv) S / du^ku dv^kv at (u, v): dim() values.
  [[nodiscard]] std::vector<Real> derivative(Real u, Real v, int ku, int kv,
                                             boundary b = boundary::error) const {
    std::vector<Real> out(self().dim());
    self().eval(u, v, std::span<Real>(out), ku, kv, b);
    return out;
  }

 protected:
  /// Zeroes the entries with ku + kv > n of a derivatives() table of order n.
  void clear_above_total_order(std::size_t n, std::span<Real> out) const {
    const std::size_t d = self().dim();
    for (std::size_t k = 0; k <= n; ++k)
      for (std::size_t l = n - k + 1; l <= n; ++l)
        std::fill_n(out.begin() + static_cast<std::ptrdiff_t>((k * (n + 1) + l) * d), d, Real(0));
  }

 private:
  [[nodiscard]] const Form& self() const noexcept { return static_cast<const Form&>(*this); }
};

}  // namespace detail

/// A tensor-product B-spline surface of degrees (p, q) on knot vectors U and V with an
/// nu x nv control net in `dim` dimensions (nu = U.count(), nv = V.count()).
///
/// Control points are flat, rows along u, each row a list along v: point (i, j) at
/// [(i * nv + j) * dim, ... + dim) — the order of the JSON surface document's
/// "control_points" (docs/surfaces.md).
///
/// Guarantees: C^{p-k} across a u-knot of multiplicity k (likewise in v); inside the convex
/// hull of the (p + 1)(q + 1) active points; affine invariant; with clamped knots its corners
/// are the corner control points and its boundary curves the B-spline curves of the boundary
/// rows and columns. Exact for exact Real. At a knot the right-hand limit in each direction
/// (the left one at the domain's end), as for curves.
/// @throws invalid_input  bad knots (see knot_vector), a net whose size does not fit the knot
///         vectors, a non-finite coordinate, dim == 0.
/// @throws out_of_domain  evaluation outside the domain with boundary::error, or NaN.
///
///     // the bilinear patch through (0,0,0), (0,1,0), (1,0,0), (1,1,1)
///     splinekit::bspline_surface<double> s(splinekit::knot_vector<double>::clamped(2, 1),
///                                          splinekit::knot_vector<double>::clamped(2, 1),
///                                          {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 1}, 3);
///     auto mid = s(0.5, 0.5);  // {0.5, 0.5, 0.25}
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., ch. 3.4 (A3.5, A3.6).
template <scalar Real>
class bspline_surface : public detail::surface_verbs<bspline_surface<Real>, Real> {
 public:
  bspline_surface(knot_vector<Real> u_knots, knot_vector<Real> v_knots,
                  std::vector<Real> control_points, std::size_t dim)
      : U_(std::move(u_knots)), V_(std::move(v_knots)), cp_(std::move(control_points)), dim_(dim) {
    detail::require_surface_net(U_, V_, std::span<const Real>(cp_), dim_);
  }

  [[nodiscard]] int degree_u() const noexcept { return U_.degree(); }
  [[nodiscard]] int degree_v() const noexcept { return V_.degree(); }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  /// Control points along u (rows) and along v (columns).
  [[nodiscard]] std::size_t size_u() const noexcept { return U_.count(); }
  [[nodiscard]] std::size_t size_v() const noexcept { return V_.count(); }
  [[nodiscard]] const knot_vector<Real>& knots_u() const& noexcept { return U_; }
  [[nodiscard]] const knot_vector<Real>& knots_v() const& noexcept { return V_; }
  [[nodiscard]] knot_vector<Real> knots_u() && noexcept { return std::move(U_); }
  [[nodiscard]] knot_vector<Real> knots_v() && noexcept { return std::move(V_); }
  /// The whole net, flat (see the class comment for the order).
  [[nodiscard]] std::span<const Real> control_points() const noexcept { return cp_; }
  [[nodiscard]] std::span<const Real> control_point(std::size_t i, std::size_t j) const {
    return std::span<const Real>(cp_).subspan((i * size_v() + j) * dim_, dim_);
  }
  [[nodiscard]] interval<Real> domain_u() const noexcept { return U_.domain(); }
  [[nodiscard]] interval<Real> domain_v() const noexcept { return V_.domain(); }

  /// d^(ku+kv) S / du^ku dv^kv at (u, v) into out[0..dim) (ku = kv = 0: the point); zero for
  /// an order above its degree. No allocation for the point after the first call on a thread.
  void eval(Real u, Real v, std::span<Real> out, int ku = 0, int kv = 0,
            boundary b = boundary::error) const {
    const std::size_t mu = detail::derivative_order(ku);
    const std::size_t mv = detail::derivative_order(kv);
    detail::require_output(out, 1, dim_);
    u = detail::resolve_parameter(u, domain_u(), b);
    v = detail::resolve_parameter(v, domain_v(), b, "v");
    if (mu == 0 && mv == 0) {
      thread_local std::vector<Real> work;
      detail::surface_point(U_, V_, net(), u, v, out, work);
      return;
    }
    if (mu > static_cast<std::size_t>(degree_u()) || mv > static_cast<std::size_t>(degree_v())) {
      std::fill(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(dim_), Real(0));
      return;
    }
    thread_local std::vector<Real> all;
    all.resize((mu + 1) * (mv + 1) * dim_);
    detail::surface_derivatives(U_, V_, net(), u, v, mu, mv, std::span<Real>(all));
    std::copy(all.end() - static_cast<std::ptrdiff_t>(dim_), all.end(), out.begin());
  }
  /// Every partial derivative with ku + kv <= n into out[(ku * (n + 1) + kv) * dim + c]
  /// ((n + 1)^2 * dim values; the entries with ku + kv > n are set to zero). The ku = kv = 0
  /// entry has the bits of s(u, v).
  void derivatives(Real u, Real v, int n, std::span<Real> out, boundary b = boundary::error) const {
    const std::size_t m = detail::derivative_order(n);
    detail::require_output(out, (m + 1) * (m + 1), dim_);
    u = detail::resolve_parameter(u, domain_u(), b);
    v = detail::resolve_parameter(v, domain_v(), b, "v");
    detail::surface_derivatives(U_, V_, net(), u, v, m, m, out);
    this->clear_above_total_order(m, out);
    thread_local std::vector<Real> work;
    detail::surface_point(U_, V_, net(), u, v, out.first(dim_), work);
  }

 private:
  [[nodiscard]] detail::surface_net<Real> net() const noexcept {
    return {std::span<const Real>(cp_), size_u(), size_v(), dim_};
  }

  knot_vector<Real> U_;
  knot_vector<Real> V_;
  std::vector<Real> cp_;
  std::size_t dim_;
};

/// A NURBS surface: a B-spline surface with a positive weight per control point,
/// S(u, v) = sum w_ij P_ij N_i(u) N_j(v) / sum w_ij N_i(u) N_j(v). Every operation runs on the
/// homogeneous surface (w P, w) and projects, so the quadric primitives (sphere, cylinder,
/// cone, torus) are exact. Weights are flat in the net's order (w_ij at i * nv + j).
/// @throws invalid_input  as bspline_surface, and for a weight that is not finite and
///         positive or a weight count that differs from the control point count.
/// @throws numerical_error  if extrapolation reaches a point where the weight sum is zero.
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., ch. 4.4 (A4.3, A4.4).
template <scalar Real>
class nurbs_surface : public detail::surface_verbs<nurbs_surface<Real>, Real> {
 public:
  nurbs_surface(knot_vector<Real> u_knots, knot_vector<Real> v_knots,
                std::vector<Real> control_points, std::vector<Real> weights, std::size_t dim)
      : hom_(
            make_homogeneous(std::move(u_knots), std::move(v_knots), control_points, weights, dim)),
        cp_(std::move(control_points)),
        w_(std::move(weights)),
        dim_(dim) {}

  [[nodiscard]] int degree_u() const noexcept { return hom_.degree_u(); }
  [[nodiscard]] int degree_v() const noexcept { return hom_.degree_v(); }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  [[nodiscard]] std::size_t size_u() const noexcept { return hom_.size_u(); }
  [[nodiscard]] std::size_t size_v() const noexcept { return hom_.size_v(); }
  [[nodiscard]] const knot_vector<Real>& knots_u() const& noexcept { return hom_.knots_u(); }
  [[nodiscard]] const knot_vector<Real>& knots_v() const& noexcept { return hom_.knots_v(); }
  /// Cartesian control points, flat in the net's order.
  [[nodiscard]] std::span<const Real> control_points() const noexcept { return cp_; }
  [[nodiscard]] std::span<const Real> control_point(std::size_t i, std::size_t j) const {
    return std::span<const Real>(cp_).subspan((i * size_v() + j) * dim_, dim_);
  }
  [[nodiscard]] std::span<const Real> weights() const noexcept { return w_; }
  [[nodiscard]] Real weight(std::size_t i, std::size_t j) const { return w_[i * size_v() + j]; }
  /// The homogeneous surface (w x_1, ..., w x_d, w): dim + 1 coordinates per point.
  [[nodiscard]] const bspline_surface<Real>& homogeneous() const& noexcept { return hom_; }
  [[nodiscard]] interval<Real> domain_u() const noexcept { return hom_.domain_u(); }
  [[nodiscard]] interval<Real> domain_v() const noexcept { return hom_.domain_v(); }

  /// d^(ku+kv) S / du^ku dv^kv at (u, v) into out[0..dim) by the quotient rule (A4.4).
  void eval(Real u, Real v, std::span<Real> out, int ku = 0, int kv = 0,
            boundary b = boundary::error) const {
    const std::size_t mu = detail::derivative_order(ku);
    const std::size_t mv = detail::derivative_order(kv);
    detail::require_output(out, 1, dim_);
    u = detail::resolve_parameter(u, domain_u(), b);
    v = detail::resolve_parameter(v, domain_v(), b, "v");
    const std::size_t h = dim_ + 1;
    if (mu == 0 && mv == 0) {
      thread_local std::vector<Real> work, p;
      p.resize(h);
      detail::surface_point(hom_.knots_u(), hom_.knots_v(), hom_net(), u, v, std::span<Real>(p),
                            work);
      const Real w = p[dim_];
      if (!(w > Real(0)))
        throw numerical_error(detail::cat("the weight sum at (u, v) = (", u, ", ", v, ") is ", w,
                                          " (extrapolated too far from the domain)"));
      for (std::size_t c = 0; c < dim_; ++c) out[c] = p[c] / w;
      return;
    }
    thread_local std::vector<Real> hom, all;
    hom.resize((mu + 1) * (mv + 1) * h);
    all.resize((mu + 1) * (mv + 1) * dim_);
    detail::surface_derivatives(hom_.knots_u(), hom_.knots_v(), hom_net(), u, v, mu, mv,
                                std::span<Real>(hom));
    detail::rational_surface_derivatives(std::span<const Real>(hom), mu, mv, dim_, u, v,
                                         std::span<Real>(all));
    std::copy(all.end() - static_cast<std::ptrdiff_t>(dim_), all.end(), out.begin());
  }
  /// Every partial derivative with ku + kv <= n, laid out as bspline_surface::derivatives.
  void derivatives(Real u, Real v, int n, std::span<Real> out, boundary b = boundary::error) const {
    const std::size_t m = detail::derivative_order(n);
    detail::require_output(out, (m + 1) * (m + 1), dim_);
    u = detail::resolve_parameter(u, domain_u(), b);
    v = detail::resolve_parameter(v, domain_v(), b, "v");
    std::vector<Real> hom((m + 1) * (m + 1) * (dim_ + 1));
    detail::surface_derivatives(hom_.knots_u(), hom_.knots_v(), hom_net(), u, v, m, m,
                                std::span<Real>(hom));
    detail::rational_surface_derivatives(std::span<const Real>(hom), m, m, dim_, u, v, out);
    this->clear_above_total_order(m, out);
    eval(u, v, out.first(dim_), 0, 0, boundary::extrapolate);  // the bits of s(u, v)
  }

 private:
  [[nodiscard]] detail::surface_net<Real> hom_net() const noexcept {
    return {hom_.control_points(), size_u(), size_v(), dim_ + 1};
  }
  static bspline_surface<Real> make_homogeneous(knot_vector<Real> U, knot_vector<Real> V,
                                                const std::vector<Real>& cp,
                                                const std::vector<Real>& w, std::size_t dim) {
    detail::require_surface_net(U, V, std::span<const Real>(cp), dim);
    const std::size_t n = U.count() * V.count();
    if (w.size() != n)
      throw invalid_input(detail::cat("weights has ", w.size(), " values for ", U.count(), " x ",
                                      V.count(), " = ", n, " control points"));
    const std::size_t nv = V.count();
    for (std::size_t k = 0; k < n; ++k)
      if (!(w[k] > Real(0)) || !detail::is_finite(w[k]))
        throw invalid_input(detail::cat("weights[", k / nv, "][", k % nv, "] = ", w[k],
                                        " must be finite and positive"));
    std::vector<Real> h;
    h.reserve(n * (dim + 1));
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < dim; ++c) h.push_back(w[k] * cp[k * dim + c]);
      h.push_back(w[k]);
    }
    return bspline_surface<Real>(std::move(U), std::move(V), std::move(h), dim + 1);
  }

  bspline_surface<Real> hom_;
  std::vector<Real> cp_;
  std::vector<Real> w_;
  std::size_t dim_;
};

}  // namespace splinekit
