// SPDX-License-Identifier: MIT
#pragma once
// bspline_surface<Real> and nurbs_surface<Real>: tensor-product B-spline and NURBS surfaces
// S(u, v) = sum_i sum_j N_{i,p}(u) N_{j,q}(v) P_ij (NURBS: with weights w_ij, projected).
// The same verbs as the curves (docs/vocabulary.md) with (u, v) for u and a pair of orders
// (ku, kv) for k: s(u, v), s.eval(u, v, out, ku, kv, b), s.derivative(u, v, ku, kv, b),
// s.derivatives(u, v, n, out, b), domain_u(), domain_v(), degree_u(), degree_v(), dim().

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/surface.hpp>
#include <splinekit/detail/surface_ops.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// The first (E, F, G) and second (L, M, N) fundamental forms of a 3-D surface at (u, v):
/// I = E du^2 + 2 F du dv + G dv^2 with E = Su.Su, F = Su.Sv, G = Sv.Sv, and
/// II = L du^2 + 2 M du dv + N dv^2 with L = Suu.n, M = Suv.n, N = Svv.n for the unit normal
/// n = Su x Sv / |Su x Sv|.
template <class Real>
struct surface_fundamental_forms {
  Real E, F, G, L, M, N;
};

/// The curvatures of a 3-D surface at (u, v). Signs follow the normal n = Su x Sv / |Su x Sv|:
/// a normal curvature is positive where the surface bends towards n (a sphere whose normal
/// points outwards has k1 = k2 = mean = -1/R). `gaussian` = k1 k2, `mean` = (k1 + k2) / 2,
/// k1 >= k2 the principal curvatures, d1 and d2 their unit principal directions (tangent,
/// d2 = normal x d1; at an umbilic, k1 = k2 up to rounding, every tangent is principal and d1
/// is the direction of Su).
template <class Real>
struct surface_curvature {
  Real gaussian, mean, k1, k2;
  std::array<Real, 3> d1, d2, normal;
};

/// A surface form: bspline_surface or nurbs_surface (what the surface tools — tessellation,
/// closest points, intersections — accept), told apart from the curve forms by its two
/// degrees and domains.
template <class S>
concept surface_form = requires(const S& s) {
  s.degree_u();
  s.degree_v();
  s.domain_u();
  s.domain_v();
};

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

  /// The unit normal Su x Sv / |Su x Sv| of a 3-D surface at (u, v). At a degenerate point
  /// where one tangent vanishes (the pole of a sphere, a collapsed edge, a cone's apex) the
  /// limit of the normal from inside the domain, from the mixed second derivative: Suv x Sv
  /// where Su = 0 (negated at the top of the v domain), Su x Suv where Sv = 0 (negated at
  /// the top of the u domain). A tangent counts as vanished below 1024 eps times the other.
  /// Floating point only (a unit vector needs a square root).
  /// @throws invalid_input  dim() != 3
  /// @throws out_of_domain  (u, v) outside the domain with boundary::error
  /// @throws numerical_error  parallel tangents, or both tangents and the limit vanish —
  ///         the message names (u, v)
  [[nodiscard]] std::array<Real, 3> normal(
      Real u, Real v, boundary b = boundary::error) const requires std::floating_point<Real> {
    const auto t = second_order(u, v, b);
    const auto [nu, nv] = tangent_noise(u, v);
    return detail::surface_normal(detail::second_order_table<Real>{t.data()}, u, v,
                                  u == self().domain_u().hi, v == self().domain_v().hi, nu, nv);
  }
  /// E, F, G, L, M, N at (u, v) of a 3-D surface (see surface_fundamental_forms).
  /// @throws numerical_error  at a degenerate point (Su x Sv = 0), naming (u, v); else as normal()
  [[nodiscard]] surface_fundamental_forms<Real> fundamental_forms(
      Real u, Real v, boundary b = boundary::error) const requires std::floating_point<Real> {
    const auto t = second_order(u, v, b);
    const auto [nu, nv] = tangent_noise(u, v);
    const auto f =
        detail::fundamental_forms_at(detail::second_order_table<Real>{t.data()}, u, v, nu, nv);
    return {f.E, f.F, f.G, f.L, f.M, f.N};
  }
  /// Gaussian, mean and principal curvatures and principal directions at (u, v) of a 3-D
  /// surface (see surface_curvature). From the fundamental forms: K = (LN - M^2)/(EG - F^2),
  /// H = (EN - 2FM + GL) / (2(EG - F^2)), k = H +- sqrt(H^2 - K).
  /// @throws numerical_error  at a degenerate point (Su x Sv = 0), naming (u, v); else as normal()
  [[nodiscard]] surface_curvature<Real> curvature(
      Real u, Real v, boundary b = boundary::error) const requires std::floating_point<Real> {
    const auto t = second_order(u, v, b);
    const detail::second_order_table<Real> tab{t.data()};
    const auto [nu, nv] = tangent_noise(u, v);
    const auto f = detail::fundamental_forms_at(tab, u, v, nu, nv);
    surface_curvature<Real> c{};
    detail::curvatures_from(f, tab, c.gaussian, c.mean, c.k1, c.k2, c.d1, c.d2);
    c.normal = f.normal;
    return c;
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
  // The derivatives table of order 2 at (u, v) of a 3-D surface; u and v become the resolved
  // parameters.
  std::array<Real, 27> second_order(Real& u, Real& v, boundary b) const {
    if (self().dim() != 3)
      throw invalid_input(
          detail::cat("normals and curvatures need a surface in 3-D; it has dim = ", self().dim()));
    std::array<Real, 27> t{};
    self().derivatives(u, v, 2, std::span<Real>(t), b);
    u = detail::resolve_parameter(u, self().domain_u(), b);
    v = detail::resolve_parameter(v, self().domain_v(), b, "v");
    return t;
  }
  // The size of the terms summed into Su and Sv at a resolved (u, v): max |P| p / (span
  // width); their rounding noise decides when a tangent has vanished.
  std::pair<Real, Real> tangent_noise(const Real& u, const Real& v) const {
    Real big(0);
    for (const Real& x : self().control_points()) big = std::max(big, x < Real(0) ? -x : x);
    const auto term = [&](const knot_vector<Real>& k, const Real& x) {
      const std::size_t s = k.find_span(x);
      return big * from_int<Real>(k.degree()) / (k[s + 1] - k[s]);
    };
    return {term(self().knots_u(), u), term(self().knots_v(), v)};
  }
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

  // --- Operations. Along u each is the curve operation on the rows of the net (a curve
  // whose control points are whole rows); along v on its columns. Exact for exact Real.
  // Errors from the column curve are prefixed "along v: " (their parameter is then v).

  /// The same surface with u inserted `times` times (Boehm, on every row at once).
  /// @throws invalid_input  u outside the domain, or its multiplicity would exceed p + 1
  [[nodiscard]] bspline_surface insert_knot_u(Real u, std::size_t times = 1) const {
    return along_u([&](const bspline<Real>& c) { return c.insert_knot(u, times); });
  }
  /// The same surface with v inserted `times` times.
  [[nodiscard]] bspline_surface insert_knot_v(Real v, std::size_t times = 1) const {
    return along_v([&](const bspline<Real>& c) { return c.insert_knot(v, times); });
  }
  /// The same surface with all of `knots` (any order, repeats allowed) inserted along u (A5.4).
  [[nodiscard]] bspline_surface refine_u(std::vector<Real> knots) const {
    return along_u([&](const bspline<Real>& c) { return c.refine(knots); });
  }
  /// The same surface with all of `knots` inserted along v.
  [[nodiscard]] bspline_surface refine_v(std::vector<Real> knots) const {
    return along_v([&](const bspline<Real>& c) { return c.refine(knots); });
  }
  /// The same surface with the degree in u raised by `times` (continuity at every knot kept;
  /// clamped at the domain's ends, as bspline::elevate).
  [[nodiscard]] bspline_surface elevate_u(std::size_t times = 1) const {
    return along_u([&](const bspline<Real>& c) { return c.elevate(times); });
  }
  /// The same surface with the degree in v raised by `times`.
  [[nodiscard]] bspline_surface elevate_v(std::size_t times = 1) const {
    return along_v([&](const bspline<Real>& c) { return c.elevate(times); });
  }
  /// Two surfaces on [lo, u] x V and [u, hi] x V that together are this one (u strictly
  /// inside the u domain).
  [[nodiscard]] std::pair<bspline_surface, bspline_surface> split_u(Real u) const {
    auto [l, r] = row_curve().split(u);
    return {from_rows(l), from_rows(r)};
  }
  /// Two surfaces on U x [lo, v] and U x [v, hi].
  [[nodiscard]] std::pair<bspline_surface, bspline_surface> split_v(Real v) const {
    auto [l, r] = prefixed_v([&] { return column_curve().split(v); });
    return {from_columns(l), from_columns(r)};
  }
  /// The iso-parameter curve v -> S(u0, v), a B-spline curve on the v knots, exact: its
  /// control points are the rows combined with the u basis at u0. `b` as for evaluation.
  [[nodiscard]] bspline<Real> iso_u(Real u0, boundary b = boundary::error) const {
    std::vector<Real> q(size_v() * dim_);
    row_curve().eval(u0, std::span<Real>(q), 0, b);
    return bspline<Real>(V_, std::move(q), dim_);
  }
  /// The iso-parameter curve u -> S(u, v0), a B-spline curve on the u knots, exact.
  [[nodiscard]] bspline<Real> iso_v(Real v0, boundary b = boundary::error) const {
    std::vector<Real> q(size_u() * dim_);
    prefixed_v([&] {
      column_curve().eval(v0, std::span<Real>(q), 0, b);
      return 0;
    });
    return bspline<Real>(U_, std::move(q), dim_);
  }
  /// The Bézier patches of the surface over its domain: one per pair of non-empty knot spans,
  /// u-span major (patch (a, b) at a * (v spans) + b), each a bspline_surface on its own
  /// rectangle with clamped single-span knots, so its net is the (p + 1) x (q + 1) Bézier net.
  [[nodiscard]] std::vector<bspline_surface> bezier_patches() const {
    const bspline_surface r = along_u([](const bspline<Real>& c) {
                                return c.bezier_refined();
                              }).along_v([](const bspline<Real>& c) { return c.bezier_refined(); });
    const auto p = static_cast<std::size_t>(degree_u());
    const auto q = static_cast<std::size_t>(degree_v());
    const auto su = detail::bezier_spans(r.knots_u(), domain_u());
    const auto sv = detail::bezier_spans(r.knots_v(), domain_v());
    std::vector<bspline_surface> out;
    out.reserve(su.size() * sv.size());
    for (const std::size_t k : su)
      for (const std::size_t l : sv) {
        std::vector<Real> cp;
        cp.reserve((p + 1) * (q + 1) * dim_);
        for (std::size_t i = k - p; i <= k; ++i)
          for (std::size_t j = l - q; j <= l; ++j) {
            const auto pt = r.control_point(i, j);
            cp.insert(cp.end(), pt.begin(), pt.end());
          }
        out.emplace_back(detail::single_span_knots(r.knots_u(), k),
                         detail::single_span_knots(r.knots_v(), l), std::move(cp), dim_);
      }
    return out;
  }

 private:
  [[nodiscard]] detail::surface_net<Real> net() const noexcept {
    return {std::span<const Real>(cp_), size_u(), size_v(), dim_};
  }
  // The net as a curve in u whose points are the rows, and as a curve in v of the columns.
  [[nodiscard]] bspline<Real> row_curve() const { return bspline<Real>(U_, cp_, size_v() * dim_); }
  [[nodiscard]] bspline<Real> column_curve() const {
    return bspline<Real>(
        V_, detail::transpose_net(std::span<const Real>(cp_), size_u(), size_v(), dim_),
        size_u() * dim_);
  }
  [[nodiscard]] bspline_surface from_rows(const bspline<Real>& r) const {
    const auto c = r.control_points();
    return bspline_surface(r.knots(), V_, std::vector<Real>(c.begin(), c.end()), dim_);
  }
  [[nodiscard]] bspline_surface from_columns(const bspline<Real>& r) const {
    return bspline_surface(
        U_, r.knots(), detail::transpose_net(r.control_points(), r.knots().count(), size_u(), dim_),
        dim_);
  }
  template <class F>
  [[nodiscard]] bspline_surface along_u(F&& f) const {
    return from_rows(f(row_curve()));
  }
  template <class F>
  [[nodiscard]] bspline_surface along_v(F&& f) const {
    return from_columns(prefixed_v([&] { return f(column_curve()); }));
  }
  template <class F>
  static auto prefixed_v(F&& f) {
    try {
      return f();
    } catch (const invalid_input& e) {
      throw invalid_input(detail::cat("along v: ", e.what()));
    } catch (const out_of_domain& e) {
      throw out_of_domain(detail::cat("along v: ", e.what()));
    }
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
  /// The NURBS surface whose homogeneous surface (w x_1, ..., w x_d, w) is `homogeneous`.
  /// @throws invalid_input  dim() < 2, or a last coordinate (weight) that is not positive
  explicit nurbs_surface(bspline_surface<Real> homogeneous)
      : hom_(std::move(homogeneous)), dim_(hom_.dim() - 1) {
    if (hom_.dim() < 2)
      throw invalid_input(
          detail::cat("a homogeneous surface needs dim >= 2; it has dim = ", hom_.dim()));
    const std::size_t h = hom_.dim(), n = size_u() * size_v();
    const auto c = hom_.control_points();
    cp_.reserve(n * dim_);
    w_.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Real w = c[k * h + dim_];
      if (!(w > Real(0)))
        throw invalid_input(detail::cat("weights[", k / size_v(), "][", k % size_v(), "] = ", w,
                                        " must be finite and positive"));
      for (std::size_t i = 0; i < dim_; ++i) cp_.push_back(c[k * h + i] / w);
      w_.push_back(w);
    }
  }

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

  // --- Operations, on the homogeneous surface (so exact, and the weights follow).
  [[nodiscard]] nurbs_surface insert_knot_u(Real u, std::size_t times = 1) const {
    return nurbs_surface(hom_.insert_knot_u(u, times));
  }
  [[nodiscard]] nurbs_surface insert_knot_v(Real v, std::size_t times = 1) const {
    return nurbs_surface(hom_.insert_knot_v(v, times));
  }
  [[nodiscard]] nurbs_surface refine_u(std::vector<Real> knots) const {
    return nurbs_surface(hom_.refine_u(std::move(knots)));
  }
  [[nodiscard]] nurbs_surface refine_v(std::vector<Real> knots) const {
    return nurbs_surface(hom_.refine_v(std::move(knots)));
  }
  [[nodiscard]] nurbs_surface elevate_u(std::size_t times = 1) const {
    return nurbs_surface(hom_.elevate_u(times));
  }
  [[nodiscard]] nurbs_surface elevate_v(std::size_t times = 1) const {
    return nurbs_surface(hom_.elevate_v(times));
  }
  [[nodiscard]] std::pair<nurbs_surface, nurbs_surface> split_u(Real u) const {
    auto [l, r] = hom_.split_u(u);
    return {nurbs_surface(std::move(l)), nurbs_surface(std::move(r))};
  }
  [[nodiscard]] std::pair<nurbs_surface, nurbs_surface> split_v(Real v) const {
    auto [l, r] = hom_.split_v(v);
    return {nurbs_surface(std::move(l)), nurbs_surface(std::move(r))};
  }
  /// The iso curve v -> S(u0, v) as a NURBS curve (exact).
  [[nodiscard]] nurbs<Real> iso_u(Real u0, boundary b = boundary::error) const {
    return nurbs<Real>(hom_.iso_u(u0, b));
  }
  /// The iso curve u -> S(u, v0) as a NURBS curve (exact).
  [[nodiscard]] nurbs<Real> iso_v(Real v0, boundary b = boundary::error) const {
    return nurbs<Real>(hom_.iso_v(v0, b));
  }
  /// The rational Bézier patches (as bspline_surface::bezier_patches).
  [[nodiscard]] std::vector<nurbs_surface> bezier_patches() const {
    std::vector<nurbs_surface> out;
    for (auto& h : hom_.bezier_patches()) out.emplace_back(std::move(h));
    return out;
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
