// SPDX-License-Identifier: MIT
#pragma once
// Gridded data: tensor-product splines s(x_0, ..., x_{N-1}) through values on a rectilinear
// grid, any degree and end conditions per axis (not-a-knot, natural, clamped, periodic), built
// by 1-D interpolation along each axis in turn (interpolate.hpp, periodic.hpp). Evaluation at
// points, partial derivatives per axis, batches and grids; the 2-D case as a bspline_surface.

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/grid_spline.hpp>
#include <splinekit/detail/surface_batch.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/periodic.hpp>
#include <splinekit/scalar.hpp>
#include <splinekit/surface.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// An end condition of one axis of interpolate_grid().
enum class grid_end {
  /// SciPy's default (make_interp_spline, RectBivariateSpline with s = 0): odd degree p: the
  /// knots are the data with (p - 1) / 2 interior ones left out at each end (not-a-knot);
  /// even p: midpoints (knot_placement::scipy).
  not_a_knot,
  /// s'' = 0 at the end (degree 3 only, as SciPy's bc_type='natural').
  natural,
  /// s' = the axis' slope at the end (degree 3 only, as bc_type=((1, a), (1, b))). The slope
  /// is one number for the whole face of the grid at that end.
  clamped,
  /// s and its first p - 1 derivatives agree at both ends (both ends periodic; the values on
  /// the last grid line must equal those on the first): SciPy's bc_type='periodic'. The axis
  /// then evaluates with period x_{n-1} - x_0 everywhere.
  periodic
};

/// The degree and end conditions of one axis of interpolate_grid().
template <scalar Real>
struct grid_axis {
  int degree = 3;
  grid_end start = grid_end::not_a_knot, end = grid_end::not_a_knot;
  Real start_slope = Real(0), end_slope = Real(0);  ///< grid_end::clamped
};

/// A tensor-product spline of N >= 1 variables: s(x) = sum_k c_k prod_a B_{k_a, p_a}(x_a)
/// with a knot vector per axis and a coefficient array in C order (the last axis fastest:
/// c at ((k_0 n_1 + k_1) n_2 + k_2) ... for n_a = knots(a).count()).
///
/// Guarantees: as the 1-D B-spline along each axis (C^{p_a - m} across a knot of
/// multiplicity m); exact for exact Real; at a knot the right-hand limit (the left one at the
/// domain's end). Evaluation O(prod (p_a + 1) + sum p_a^2) a point; grid() contracts one axis
/// at a time, O(sum_a (p_a + 1) (points so far)). Periodic axes wrap their coordinate.
/// @throws invalid_input  no axes, a coefficient count that is not prod n_a, non-finite
///         coefficients.
/// @throws out_of_domain  a coordinate outside its axis' domain with boundary::error, or NaN.
///
/// Reference: de Boor, "A Practical Guide to Splines", ch. XVII (tensor-product splines).
template <scalar Real>
class grid_spline {
 public:
  grid_spline(std::vector<knot_vector<Real>> knots, std::vector<Real> coefficients,
              std::vector<bool> periodic = {})
      : t_(std::move(knots)), c_(std::move(coefficients)), periodic_(std::move(periodic)) {
    if (t_.empty()) throw invalid_input("a grid spline needs at least one axis");
    periodic_.resize(t_.size(), false);
    std::size_t total = 1;
    for (const auto& t : t_) {
      shape_.push_back(t.count());
      total *= t.count();
    }
    if (c_.size() != total)
      throw invalid_input(detail::cat("coefficients has ", c_.size(), " values; the knots give ",
                                      detail::cat_shape(shape_), " = ", total));
    detail::require_finite(std::span<const Real>(c_), "coefficients");
  }

  /// The number of variables N.
  [[nodiscard]] std::size_t ndim() const noexcept { return t_.size(); }
  [[nodiscard]] int degree(std::size_t axis) const { return t_.at(axis).degree(); }
  [[nodiscard]] const knot_vector<Real>& knots(std::size_t axis) const { return t_.at(axis); }
  [[nodiscard]] interval<Real> domain(std::size_t axis) const { return t_.at(axis).domain(); }
  [[nodiscard]] bool periodic(std::size_t axis) const { return periodic_.at(axis); }
  /// Coefficients per axis (knots(a).count()).
  [[nodiscard]] std::span<const std::size_t> shape() const noexcept { return shape_; }
  /// All coefficients, C order.
  [[nodiscard]] std::span<const Real> coefficients() const noexcept { return c_; }

  /// s(x), x with ndim() coordinates.
  [[nodiscard]] Real operator()(std::span<const Real> x, boundary b = boundary::error) const {
    return derivative(x, {}, b);
  }
  /// s(x, y) for a 2-D spline (and s(x) for 1-D: pass one value).
  [[nodiscard]] Real operator()(Real x, Real y, boundary b = boundary::error) const {
    const Real p[2] = {x, y};
    return derivative(std::span<const Real>(p, 2), {}, b);
  }
  /// The partial derivative d^(k_0 + ... ) s / dx_0^k_0 ... at x (orders empty: the value).
  [[nodiscard]] Real derivative(std::span<const Real> x, std::span<const int> orders,
                                boundary b = boundary::error) const {
    Real out;
    eval(x, std::span<Real>(&out, 1), orders, b);
    return out;
  }
  /// Values (or the partial derivative of the given orders) at many points: x holds
  /// out.size() points of ndim() coordinates each, point-major.
  void eval(std::span<const Real> x, std::span<Real> out, std::span<const int> orders = {},
            boundary b = boundary::error) const {
    const std::size_t n = ndim();
    if (x.size() != out.size() * n)
      throw invalid_input(detail::cat("x has ", x.size(), " values; ", out.size(), " points in ", n,
                                      " dimensions need ", out.size() * n));
    const auto ord = check_orders(orders);
    if (std::is_floating_point_v<Real> && n == 2 && ord[0] == 0 && ord[1] == 0 &&
        detail::use_span_poly(t_[0], t_[1], out.size()) && out.size() >= 64 &&
        out.size() >= 2 * (shape_[0] + shape_[1])) {
      // many points of a 2-D spline: the surfaces' division-free scattered kernel (dim 1)
      std::vector<Real> copy;
      const Real* pts =
          detail::resolved_pairs(x, domain(0), domain(1), periodic_[0], periodic_[1], copy,
                                 [&](const Real& xa, int a, std::size_t) {
                                   return coordinate(xa, static_cast<std::size_t>(a), b);
                                 });
      if constexpr (std::is_floating_point_v<Real>) {
        detail::span_poly_scattered(
            t_[0], t_[1],
            detail::surface_net<Real>{std::span<const Real>(c_), shape_[0], shape_[1], 1}, pts,
            out.size(), out.data(), 1);
        return;
      }
    }
    std::size_t stride = 0;
    for (const auto& t : t_) stride = std::max(stride, static_cast<std::size_t>(t.degree()) + 1);
    std::vector<Real> basis(n * stride), work;
    std::vector<std::size_t> first(n), width(n);
    for (std::size_t a = 0; a < n; ++a) width[a] = static_cast<std::size_t>(t_[a].degree()) + 1;
    for (std::size_t i = 0; i < out.size(); ++i) {
      for (std::size_t a = 0; a < n; ++a) {
        const Real xa = coordinate(x[i * n + a], a, b);
        first[a] = detail::basis_row(t_[a], xa, ord[a],
                                     std::span<Real>(basis).subspan(a * stride, stride), work);
      }
      out[i] = detail::tensor_contract(
          std::span<const Real>(c_), std::span<const std::size_t>(shape_),
          std::span<const std::size_t>(first), std::span<const std::size_t>(width),
          std::span<const Real>(basis), stride);
    }
  }
  /// The values (or a partial derivative) on the grid axes[0] x axes[1] x ...: C order, the
  /// last axis fastest (z[i][j] = s(axes[0][i], axes[1][j]) in 2-D). One axis at a time: the
  /// coefficient array is contracted with the basis values of axis 0, then 1, ... in place of
  /// that axis.
  [[nodiscard]] std::vector<Real> grid(const std::vector<std::vector<Real>>& axes,
                                       std::span<const int> orders = {},
                                       boundary b = boundary::error) const {
    const std::size_t n = ndim();
    if (axes.size() != n)
      throw invalid_input(
          detail::cat("grid: ", axes.size(), " axes for a spline of ", n, " variables"));
    const auto ord = check_orders(orders);
    if (n == 2) {  // the surfaces' grid kernel (dim 1): v first, vectorized output rows
      detail::basis_table<Real> tab[2];
      std::vector<Real> work;
      for (std::size_t a = 0; a < 2; ++a) {
        const std::size_t p = static_cast<std::size_t>(t_[a].degree()), ne = axes[a].size();
        tab[a].width = p + 1;
        tab[a].span.resize(ne);
        tab[a].value.resize(ne * (p + 1));
        for (std::size_t e = 0; e < ne; ++e)
          tab[a].span[e] = p + detail::basis_row(
                                   t_[a], coordinate(axes[a][e], a, b), ord[a],
                                   std::span<Real>(tab[a].value).subspan(e * (p + 1), p + 1), work);
      }
      std::vector<Real> out(axes[0].size() * axes[1].size());
      detail::grid_contract(
          detail::surface_net<Real>{std::span<const Real>(c_), shape_[0], shape_[1], 1}, tab[0],
          tab[1], std::span<Real>(out), 1);
      return out;
    }
    // The array has shape (pre, n_a, post) while axis a is contracted: out(pre, e, post) =
    // sum_k b_e[k] cur(pre, f_e + k, post). The innermost loop runs over post (contiguous, an
    // axpy) or, for the last axis (post = 1), over the p + 1 contiguous coefficients.
    std::vector<Real> cur(c_), next, work;
    std::vector<std::size_t> len(shape_.begin(), shape_.end());
    for (std::size_t a = 0; a < n; ++a) {
      const std::size_t p = static_cast<std::size_t>(t_[a].degree()), na = len[a];
      const std::size_t ne = axes[a].size();
      std::size_t pre = 1, post = 1;
      for (std::size_t k = 0; k < a; ++k) pre *= len[k];
      for (std::size_t k = a + 1; k < n; ++k) post *= len[k];
      std::vector<Real> bas(ne * (p + 1));
      std::vector<std::size_t> f(ne);
      for (std::size_t e = 0; e < ne; ++e)
        f[e] = detail::basis_row(t_[a], coordinate(axes[a][e], a, b), ord[a],
                                 std::span<Real>(bas).subspan(e * (p + 1), p + 1), work);
      next.assign(pre * ne * post, Real(0));
      for (std::size_t i = 0; i < pre; ++i)
        for (std::size_t e = 0; e < ne; ++e) {
          const Real* w = &bas[e * (p + 1)];
          Real* dst = &next[(i * ne + e) * post];
          const Real* src = &cur[(i * na + f[e]) * post];
          if (post == 1) {
            Real acc(0);
            for (std::size_t k = 0; k <= p; ++k) acc += w[k] * src[k];
            *dst = acc;
          } else {
            for (std::size_t k = 0; k <= p; ++k)
              for (std::size_t r = 0; r < post; ++r) dst[r] += w[k] * src[k * post + r];
          }
        }
      cur.swap(next);
      len[a] = ne;
    }
    return cur;
  }

  /// The 2-D spline as a surface z = s(x, y) with control points (gx_i, gy_j, c_ij), gx and gy
  /// the Greville abscissae of the two knot vectors: a B-spline reproduces x(u) = u by them,
  /// so S(u, v) = (u, v, s(u, v)) exactly (to rounding), and the surface tools apply.
  /// @throws invalid_input  ndim() != 2.
  [[nodiscard]] bspline_surface<Real> to_surface() const {
    if (ndim() != 2)
      throw invalid_input(detail::cat("to_surface: the spline has ", ndim(), " variables, not 2"));
    const auto gx = greville(t_[0]), gy = greville(t_[1]);
    std::vector<Real> net;
    net.reserve(c_.size() * 3);
    for (std::size_t i = 0; i < shape_[0]; ++i)
      for (std::size_t j = 0; j < shape_[1]; ++j)
        net.insert(net.end(), {gx[i], gy[j], c_[i * shape_[1] + j]});
    return bspline_surface<Real>(t_[0], t_[1], std::move(net), 3);
  }

  /// The Greville abscissae (t_{i+1} + ... + t_{i+p}) / p of a knot vector.
  [[nodiscard]] static std::vector<Real> greville(const knot_vector<Real>& t) {
    const auto p = static_cast<std::size_t>(t.degree());
    std::vector<Real> g(t.count());
    for (std::size_t i = 0; i < g.size(); ++i) {
      Real s(0);
      for (std::size_t k = 1; k <= p; ++k) s += t[i + k];
      g[i] = s / detail::from_int<Real>(p);
    }
    return g;
  }

 private:
  [[nodiscard]] std::vector<std::size_t> check_orders(std::span<const int> orders) const {
    std::vector<std::size_t> ord(ndim(), 0);
    if (orders.empty()) return ord;
    if (orders.size() != ndim())
      throw invalid_input(
          detail::cat("orders has ", orders.size(), " values for ", ndim(), " variables"));
    for (std::size_t a = 0; a < ndim(); ++a) ord[a] = detail::derivative_order(orders[a]);
    return ord;
  }
  [[nodiscard]] Real coordinate(const Real& x, std::size_t a, boundary b) const {
    const auto d = t_[a].domain();
    if (!periodic_[a] && d.lo <= x && x <= d.hi) return x;  // inside: no name needed
    const char* names[] = {"x", "y", "z"};
    const std::string name = a < 3 ? std::string(names[a]) : detail::cat("x[", a, "]");
    return detail::resolve_parameter(x, domain(a), periodic_[a] ? boundary::periodic : b, name);
  }

  std::vector<knot_vector<Real>> t_;
  std::vector<Real> c_;
  std::vector<bool> periodic_;
  std::vector<std::size_t> shape_;
};

/// The tensor-product interpolant of values on the grid axes[0] x axes[1] x ... (C order,
/// the last axis fastest: values[i * n_1 + j] = z(axes[0][i], axes[1][j]) in 2-D), with a
/// degree and end conditions per axis (`options` empty: cubic not-a-knot on every axis, one
/// entry: the same for every axis). Built as 1-D interpolation along each axis in turn (each
/// one banded solve with many right-hand sides, interpolate() / interpolate_periodic()), so
/// it equals SciPy's make_interp_spline applied per axis, RectBivariateSpline(x, y, z, kx, ky,
/// s=0) for odd degrees, and RegularGridInterpolator(method='cubic') (docs/grids.md).
/// s(grid point) = value exactly in exact arithmetic, to rounding otherwise.
/// @throws invalid_input  no axes, an axis not finite and strictly increasing or with too few
///         points for its degree, a value count other than the grid's, non-finite values,
///         natural/clamped on an axis of degree other than 3, an axis with not-a-knot at one
///         end and a derivative condition at the other, periodic at one end only, periodic
///         values that differ between the first and the last grid line.
/// @throws numerical_error  a singular system (see interpolate()).
///
///     std::vector<double> x{0, 1, 2, 3}, y{0, 1, 2, 3, 4}, z;
///     for (double a : x)
///       for (double b : y) z.push_back(a * a * b);  // a cubic spline reproduces x^2 y
///     auto s = splinekit::interpolate_grid<double>({x, y}, z);
///     double v = s(1.5, 2.5);  // 5.625
template <scalar Real>
[[nodiscard]] grid_spline<Real> interpolate_grid(const std::vector<std::vector<Real>>& axes,
                                                 std::span<const std::type_identity_t<Real>> values,
                                                 std::vector<grid_axis<Real>> options = {}) {
  const std::size_t n = axes.size();
  if (n == 0) throw invalid_input("interpolate_grid: no axes");
  if (options.empty()) options.resize(1);
  if (options.size() == 1) options.resize(n, options[0]);
  if (options.size() != n)
    throw invalid_input(detail::cat("options has ", options.size(), " axes; the grid has ", n));
  std::size_t total = 1;
  for (std::size_t a = 0; a < n; ++a) {
    detail::require_increasing(std::span<const Real>(axes[a]), detail::cat("axes[", a, "]"));
    total *= axes[a].size();
  }
  if (values.size() != total) {
    std::vector<std::size_t> sh;
    for (const auto& x : axes) sh.push_back(x.size());
    throw invalid_input(detail::cat("values has ", values.size(), "; the grid ",
                                    detail::cat_shape(sh), " needs ", total));
  }
  detail::require_finite(values, "values");
  std::vector<Real> cur(values.begin(), values.end()), rot;
  std::vector<knot_vector<Real>> knots;
  std::vector<bool> periodic(n, false);
  for (std::size_t a = 0; a < n; ++a) {
    const auto& o = options[a];
    const std::span<const Real> x(axes[a]);
    const std::size_t na = x.size(), rest = cur.size() / na;
    const bool ps = o.start == grid_end::periodic, pe = o.end == grid_end::periodic;
    const std::string where = detail::cat("axis ", a, ": ");
    if (ps != pe) throw invalid_input(where + "periodic needs both ends periodic");
    auto one = [&]() -> bspline<Real> {
      try {
        if (ps) return interpolate_periodic<Real>(x, std::span<const Real>(cur), rest, o.degree);
        interpolation_options<Real> io{.degree = o.degree, .placement = knot_placement::scipy};
        const bool ds = o.start != grid_end::not_a_knot, de = o.end != grid_end::not_a_knot;
        if (ds != de) throw invalid_input("not-a-knot at one end needs not-a-knot at the other");
        if (ds && o.degree != 3)
          throw invalid_input(
              detail::cat("natural and clamped ends need degree 3, got ", o.degree));
        if (ds) {
          auto cond = [&](grid_end e, const Real& slope) {
            return e == grid_end::natural
                       ? end_derivative<Real>{2, std::vector<Real>(rest, Real(0))}
                       : end_derivative<Real>{1, std::vector<Real>(rest, slope)};
          };
          io.start.push_back(cond(o.start, o.start_slope));
          io.end.push_back(cond(o.end, o.end_slope));
        }
        return detail::interpolate_checked<Real>(x, std::span<const Real>(cur), rest, io);
      } catch (const invalid_input& e) {
        throw invalid_input(where + e.what());
      }
    }();
    periodic[a] = ps;
    const std::size_t ca = one.knots().count();
    detail::rotate_first_axis(one.control_points(), ca, rest, rot);
    cur.swap(rot);
    knots.push_back(std::move(one).knots());
  }
  return grid_spline<Real>(std::move(knots), std::move(cur), std::move(periodic));
}

/// interpolate_grid for z(x, y) on a rectilinear grid, z[i * y.size() + j] at (x[i], y[j]).
template <scalar Real>
[[nodiscard]] grid_spline<Real> interpolate_grid(const std::vector<Real>& x,
                                                 const std::vector<Real>& y,
                                                 std::span<const std::type_identity_t<Real>> z,
                                                 std::vector<grid_axis<Real>> options = {}) {
  return interpolate_grid<Real>(std::vector<std::vector<Real>>{x, y}, z, std::move(options));
}

}  // namespace splinekit
