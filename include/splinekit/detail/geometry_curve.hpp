// SPDX-License-Identifier: MIT
#pragma once
// The one internal curve interface the geometry algorithms are written against. curve_view
// adapts bspline, nurbs, ppoly and bezier to: domain, dimension, derivatives up to order 3,
// and the curve cut into rational Bézier pieces (homogeneous control points), one per
// polynomial span. Also the small vector helpers the geometry headers share. Not API.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/curve_form.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <string_view>
#include <type_traits>
#include <vector>

namespace splinekit {

namespace detail {

/// One polynomial span of a curve as a rational Bézier piece on [0, 1], mapped linearly to
/// the curve's parameters `range`. `hom` holds degree + 1 homogeneous points (w P, w),
/// dim + 1 values each; polynomial pieces have w = 1.
template <std::floating_point Real>
struct bezier_piece {
  interval<Real> range;
  std::size_t degree = 0;
  std::size_t dim = 0;
  std::vector<Real> hom;
  [[nodiscard]] std::size_t size() const noexcept { return degree + 1; }
  [[nodiscard]] Real weight(std::size_t i) const { return hom[i * (dim + 1) + dim]; }
  [[nodiscard]] Real coord(std::size_t i, std::size_t c) const {
    return hom[i * (dim + 1) + c] / weight(i);
  }
  /// The curve's parameter at local t in [0, 1].
  [[nodiscard]] Real param(Real t) const { return range.lo + (range.hi - range.lo) * t; }
};

/// Binomial coefficient as Real (small n only: degrees of curves).
template <std::floating_point Real>
[[nodiscard]] Real binomial(std::size_t n, std::size_t k) {
  Real r(1);
  for (std::size_t i = 1; i <= k; ++i) r = r * static_cast<Real>(n + 1 - i) / static_cast<Real>(i);
  return r;
}

/// Power coefficients a_j (in t on [0, 1]) to Bernstein coefficients, one coordinate with
/// `stride` between consecutive coefficients: c_i = sum_{j<=i} C(i,j)/C(n,j) a_j.
template <std::floating_point Real>
void power_to_bernstein(std::span<const Real> a, std::span<Real> c) {
  const std::size_t n = a.size() - 1;
  for (std::size_t i = 0; i <= n; ++i) {
    Real s(0);
    for (std::size_t j = 0; j <= i; ++j) s += binomial<Real>(i, j) / binomial<Real>(n, j) * a[j];
    c[i] = s;
  }
}

template <class Curve>
class curve_view {
 public:
  using real = curve_real_t<Curve>;
  using Real = real;

  explicit curve_view(const Curve& c) : dom_(c.domain()), dim_(c.dim()), engine_(make_engine(c)) {
    build_pieces(c);
    for (const auto& p : pieces_) breaks_.push_back(p.range.lo);
    breaks_.push_back(dom_.hi);
    // The control box diagonal: the length scale for every relative threshold.
    std::vector<Real> lo(dim_, std::numeric_limits<Real>::infinity()), hi(dim_, -lo[0]);
    for (const auto& p : pieces_)
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t k = 0; k < dim_; ++k) {
          lo[k] = std::min(lo[k], p.coord(i, k));
          hi[k] = std::max(hi[k], p.coord(i, k));
        }
    Real s(0);
    for (std::size_t k = 0; k < dim_; ++k) s += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    scale_ = std::sqrt(s);
  }

  [[nodiscard]] interval<Real> domain() const noexcept { return dom_; }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  /// Piece boundaries: domain().lo, every breakpoint where smoothness may drop, domain().hi.
  [[nodiscard]] const std::vector<Real>& breaks() const noexcept { return breaks_; }
  [[nodiscard]] const std::vector<bezier_piece<Real>>& pieces() const noexcept { return pieces_; }
  /// Diagonal of the control points' box (0 for a curve that is one point).
  [[nodiscard]] Real scale() const noexcept { return scale_; }

  /// Value and derivatives 0..n (n <= 3 in practice) at u in the domain: (n+1)*dim values.
  void derivatives(Real u, int n, std::span<Real> out) const {
    if constexpr (std::is_same_v<Curve, ppoly<Real>>) {
      for (int m = 0; m <= n; ++m)
        engine_.eval(u, out.subspan(static_cast<std::size_t>(m) * dim_, dim_), m);
    } else {
      engine_.derivatives(u, n, out);
    }
  }
  void point(Real u, std::span<Real> out) const { derivatives(u, 0, out); }
  [[nodiscard]] std::vector<Real> point(Real u) const {
    std::vector<Real> p(dim_);
    derivatives(u, 0, p);
    return p;
  }
  /// |C'(u)|.
  [[nodiscard]] Real speed(Real u) const {
    thread_local std::vector<Real> d;
    d.resize(2 * dim_);
    derivatives(u, 1, d);
    Real s(0);
    for (std::size_t k = 0; k < dim_; ++k) s += d[dim_ + k] * d[dim_ + k];
    return std::sqrt(s);
  }

 private:
  using engine_type = std::conditional_t<std::is_same_v<Curve, bezier<Real>>, bspline<Real>, Curve>;

  void build_pieces(const Curve& c) {
    const std::size_t d1 = dim_ + 1;
    if constexpr (std::is_same_v<Curve, bezier<Real>>) {
      bezier_piece<Real> p{{Real(0), Real(1)}, c.size() - 1, dim_, {}};
      for (std::size_t i = 0; i < c.size(); ++i) {
        for (std::size_t k = 0; k < dim_; ++k) p.hom.push_back(c.control_points()[i * dim_ + k]);
        p.hom.push_back(Real(1));
      }
      pieces_.push_back(std::move(p));
    } else if constexpr (std::is_same_v<Curve, bspline<Real>>) {
      const auto deg = static_cast<std::size_t>(c.degree());
      for (auto& seg : c.bezier_segments()) {
        bezier_piece<Real> p{seg.range, deg, dim_, {}};
        for (std::size_t i = 0; i <= deg; ++i) {
          for (std::size_t k = 0; k < dim_; ++k) p.hom.push_back(seg.control_points[i * dim_ + k]);
          p.hom.push_back(Real(1));
        }
        pieces_.push_back(std::move(p));
      }
    } else if constexpr (std::is_same_v<Curve, nurbs<Real>>) {
      const auto deg = static_cast<std::size_t>(c.degree());
      for (auto& seg : c.homogeneous().bezier_segments())
        pieces_.push_back(bezier_piece<Real>{seg.range, deg, dim_, std::move(seg.control_points)});
    } else {
      // ppoly: segment k is sum_j a_j s^j with s = u - x_k in [0, h]; in t = s / h the
      // coefficients are a_j h^j, then power -> Bernstein.
      const std::size_t order = c.order();
      const auto x = c.breakpoints();
      std::vector<Real> a(order), b(order);
      for (std::size_t k = 0; k + 1 < x.size(); ++k) {
        const Real h = x[k + 1] - x[k];
        bezier_piece<Real> p{{x[k], x[k + 1]}, order - 1, dim_, std::vector<Real>(order * d1)};
        for (std::size_t q = 0; q < dim_; ++q) {
          Real hp(1);
          for (std::size_t j = 0; j < order; ++j) {
            a[j] = c.coefficient(k, j, q) * hp;
            hp *= h;
          }
          power_to_bernstein<Real>(a, b);
          for (std::size_t i = 0; i < order; ++i) p.hom[i * d1 + q] = b[i];
        }
        for (std::size_t i = 0; i < order; ++i) p.hom[i * d1 + dim_] = Real(1);
        pieces_.push_back(std::move(p));
      }
    }
  }

  interval<Real> dom_;
  std::size_t dim_;
  engine_type engine_;
  std::vector<bezier_piece<Real>> pieces_;
  std::vector<Real> breaks_;
  Real scale_ = Real(0);

  static engine_type make_engine(const Curve& c) {
    if constexpr (std::is_same_v<Curve, bezier<Real>>) {
      return to_bspline(c);
    } else {
      return c;
    }
  }
};

// ---- small vector helpers on flat spans -------------------------------------------------

template <std::floating_point Real>
[[nodiscard]] Real dot(std::span<const Real> a, std::span<const Real> b) {
  Real s(0);
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
template <std::floating_point Real>
[[nodiscard]] Real norm(std::span<const Real> a) {
  // Scaled so that squaring cannot overflow for any finite input.
  Real m(0);
  for (const Real& x : a) m = std::max(m, std::abs(x));
  if (m == Real(0)) return Real(0);
  Real s(0);
  for (const Real& x : a) s += (x / m) * (x / m);
  return m * std::sqrt(s);
}
template <std::floating_point Real>
[[nodiscard]] Real distance(std::span<const Real> a, std::span<const Real> b) {
  Real m(0);
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  if (m == Real(0)) return Real(0);
  Real s(0);
  for (std::size_t i = 0; i < a.size(); ++i) s += ((a[i] - b[i]) / m) * ((a[i] - b[i]) / m);
  return m * std::sqrt(s);
}

/// Distance from point q to the segment [a, b] (to a when a == b).
template <std::floating_point Real>
[[nodiscard]] Real distance_to_segment(std::span<const Real> q, std::span<const Real> a,
                                       std::span<const Real> b) {
  Real ab2(0), t(0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    ab2 += (b[i] - a[i]) * (b[i] - a[i]);
    t += (q[i] - a[i]) * (b[i] - a[i]);
  }
  t = ab2 > Real(0) ? std::clamp(t / ab2, Real(0), Real(1)) : Real(0);
  Real s(0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Real e = q[i] - (a[i] + t * (b[i] - a[i]));
    s += e * e;
  }
  return std::sqrt(s);
}

// ---- argument checks shared by the geometry headers ---------------------------------------

template <std::floating_point Real>
void require_tolerance(Real tol, std::string_view name = "tolerance") {
  if (!(tol > Real(0)) || !std::isfinite(tol))
    throw invalid_input(cat(name, " = ", tol, " must be positive and finite"));
}

template <std::floating_point Real>
void require_in_domain(Real u, interval<Real> d, std::string_view name = "u") {
  if (!std::isfinite(u)) throw out_of_domain(cat(name, " = ", u, " is not finite"));
  if (!d.contains(u))
    throw out_of_domain(cat(name, " = ", u, " is outside the domain [", d.lo, ", ", d.hi, "]"));
}

template <std::floating_point Real>
void require_query_point(std::span<const Real> q, std::size_t dim, std::string_view name) {
  if (q.size() != dim)
    throw invalid_input(cat(name, " has ", q.size(), " coordinates, the curve has dim = ", dim));
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      throw invalid_input(cat(name, "[", i, "] = ", q[i], " is not finite"));
}

}  // namespace detail
}  // namespace splinekit
