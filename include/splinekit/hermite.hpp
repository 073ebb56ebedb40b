// SPDX-License-Identifier: MIT
#pragma once
// hermite_spline<Real>: a C1 (or, with different incoming and outgoing tangents, C0) piecewise
// cubic through key points with given tangents — the form that cardinal, Catmull–Rom and
// Kochanek–Bartels splines are built in. Holds a ppoly<Real> on the key parameters.

#include <cstddef>
#include <span>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/detail/form_verbs.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/ppoly.hpp>
#include <splinekit/detail/storage.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/point.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <splinekit/segment.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// What a point-based family (cardinal, Catmull–Rom, Kochanek–Bartels) uses for the missing
/// neighbour at an open end. Ignored for closed curves.
///
/// `reflect`: P_{-1} = 2 P_0 - P_1 and P_{n} = 2 P_{n-1} - P_{n-2} (the default, as in
/// three.js); `duplicate`: P_{-1} = P_0 and P_n = P_{n-1}; `tangent`: the tangents at the first
/// and last key are given (`start_tangent`, `end_tangent`, as derivatives d/du). The missing
/// key parameter is always mirrored: u_{-1} = 2 u_0 - u_1, u_n = 2 u_{n-1} - u_{n-2}.
enum class end_rule { reflect, duplicate, tangent };

/// Options of hermite_spline.
template <scalar Real>
struct hermite_options {
  /// Key parameters, strictly increasing: one per point (open) or one more than the points
  /// (closed: the last is where the curve returns to P_0). Empty: 0, 1, 2, ...
  std::vector<Real> keys{};
  /// Adds the segment from the last point back to the first (do not repeat P_0 yourself).
  bool closed = false;
};

/// A piecewise cubic Hermite curve: segment k runs from P_k (at key u_k, leaving with the
/// outgoing tangent of key k) to P_{k+1} (at u_{k+1}, arriving with the incoming tangent of key
/// k + 1).
///
/// Guarantees: passes through every point (exactly at the keys, exact for exact Real); C1 in u
/// wherever the incoming and outgoing tangents of a key are equal (always for the
/// one-tangent constructor), C0 otherwise. Tangents are derivatives d/du in the key
/// parameter u: on a segment of length h = u_{k+1} - u_k the scope text's local form on
/// [0, 1] uses h times them (see segment()). Locality: moving a point or tangent changes only
/// the two segments next to it. Build O(n dim); evaluation O(log n + dim).
/// @param points    n >= 2 points, `dim` finite values each, flat
/// @param tangents  n tangents (d/du), flat like points
/// @param dim       values per point, >= 1
/// @throws invalid_input   sizes that do not match (the message gives them), non-finite
///         values (naming the point and coordinate), keys not strictly increasing or of the
///         wrong count, two consecutive keys whose difference overflows, a closed curve whose
///         last point repeats the first.
/// @throws numerical_error a segment so short that its coefficients overflow.
/// @throws out_of_domain   evaluation outside domain() with boundary::error, or at NaN.
///
///     const std::vector<double> p{0, 0, 1, 1, 2, 0}, m{1, 1, 1, 0, 1, -1};
///     const splinekit::hermite_spline<double> h(p, m, 2);  // keys 0, 1, 2
///     auto mid = h(0.5), slope = h.derivative(1.0);           // slope == {1, 0}
///
/// Reference: the scope text, "Hermite splines"; Foley et al., "Computer Graphics", 11.2.1.
template <scalar Real>
class hermite_spline : public detail::form_verbs<hermite_spline<Real>, Real> {
  using verbs = detail::form_verbs<hermite_spline<Real>, Real>;

 public:
  using verbs::operator();
  using verbs::eval;

  /// One tangent per key, used on both sides (C1).
  hermite_spline(std::span<const Real> points, std::span<const Real> tangents, std::size_t dim,
                 const hermite_options<Real>& options = {})
      : hermite_spline(points, tangents, tangents, dim, options) {}

  /// Separate incoming and outgoing tangents per key (C0 where they differ). For an open curve
  /// the incoming tangent of the first key and the outgoing one of the last key are unused.
  hermite_spline(std::span<const Real> points, std::span<const Real> incoming,
                 std::span<const Real> outgoing, std::size_t dim,
                 const hermite_options<Real>& options = {})
      : dim_(dim),
        closed_(options.closed),
        pieces_(build(points, incoming, outgoing, dim, options)) {}

  /// Points and tangents of any point_like type.
  template <point_range R>
  hermite_spline(const R& points, const R& tangents, const hermite_options<Real>& options = {})
      : hermite_spline(std::span<const Real>(detail::flatten<Real>(points)),
                       std::span<const Real>(detail::flatten<Real>(tangents)),
                       point_traits<std::ranges::range_value_t<R>>::dim, options) {}

  /// The k-th derivative in u (k = 0: the point) into out[0..dim), without allocation; at a
  /// key the segment to the right is used.
  void eval(Real u, std::span<Real> out, int k = 0, boundary b = boundary::error) const {
    pieces_.eval(u, out, k, b);
  }
  /// The k-th derivative as a piecewise polynomial (of degree 3 - k: not a Hermite spline).
  [[nodiscard]] ppoly<Real> derivative_curve(int k = 1) const {
    return pieces_.derivative_curve(k);
  }
  /// The cubic segments as Bézier pieces, one per segment.
  [[nodiscard]] std::vector<bezier_piece<Real>> bezier_segments() const {
    return pieces_.bezier_segments();
  }
  [[nodiscard]] interval<Real> domain() const noexcept { return pieces_.domain(); }
  [[nodiscard]] int degree() const noexcept { return 3; }
  [[nodiscard]] std::size_t dim() const noexcept { return dim_; }
  [[nodiscard]] bool is_closed() const noexcept { return closed_; }
  /// Number of cubic segments (points - 1 open, points closed).
  [[nodiscard]] std::size_t segments() const noexcept { return pieces_.segments(); }
  /// The key parameters, segments() + 1 values (closed: the last one belongs to P_0 again).
  [[nodiscard]] std::span<const Real> breakpoints() const noexcept { return pieces_.breakpoints(); }
  /// Point k, k in [0, segments()] (closed: k = segments() is P_0).
  [[nodiscard]] std::span<const Real> point(std::size_t k) const { return slot(p_, k); }
  /// The derivative d/du arriving at key k (from the left), k in [0, segments()].
  [[nodiscard]] std::span<const Real> incoming_tangent(std::size_t k) const { return slot(in_, k); }
  /// The derivative d/du leaving key k (to the right), k in [0, segments()].
  [[nodiscard]] std::span<const Real> outgoing_tangent(std::size_t k) const {
    return slot(out_, k);
  }
  /// The piecewise polynomial inside (breakpoints = keys, local variable s = u - u_k): the
  /// same curve exactly, as a copy (moved out of a temporary).
  template <scalar R>
  friend ppoly<R> to_ppoly(const hermite_spline<R>& h);
  template <scalar R>
  friend ppoly<R> to_ppoly(hermite_spline<R>&& h) noexcept;

  /// Segment k in the scope text's form Q(v) = a v^3 + b v^2 + c v + d on the local v in
  /// [0, 1] (v = (u - u_k) / h): end tangents h times the d/du tangents, through the scope
  /// text's Hermite basis matrix. Exact for exact Real.
  /// @throws invalid_input  k >= segments()
  [[nodiscard]] cubic_coefficients<Real> segment(std::size_t k) const {
    if (k >= segments())
      throw invalid_input(detail::cat("segment index ", k, " is out of range: the curve has ",
                                      segments(), " segments (0 to ", segments() - 1, ")"));
    const auto x = breakpoints();
    const Real h = x[k + 1] - x[k];
    std::vector<Real> t0(dim_), t1(dim_);
    for (std::size_t c = 0; c < dim_; ++c) {
      t0[c] = out_[k * dim_ + c] * h;
      t1[c] = in_[(k + 1) * dim_ + c] * h;
    }
    return hermite_segment<Real>(point(k), point(k + 1), t0, t1);
  }

 private:
  [[nodiscard]] std::span<const Real> slot(const std::vector<Real>& v, std::size_t k) const {
    if (k > segments())
      throw invalid_input(detail::cat("key index ", k, " is out of range [0, ", segments(), "]"));
    return std::span<const Real>(v).subspan(k * dim_, dim_);
  }

  ppoly<Real> build(std::span<const Real> points, std::span<const Real> incoming,
                    std::span<const Real> outgoing, std::size_t dim,
                    const hermite_options<Real>& options) {
    detail::require_dim(dim, "points");
    if (points.size() % dim != 0)
      throw invalid_input(
          detail::cat("points has ", points.size(), " values, not a multiple of dim = ", dim));
    const std::size_t n = points.size() / dim;
    if (n < 2)
      throw invalid_input(detail::cat("a Hermite spline needs at least 2 points, got ", n));
    if (incoming.size() != points.size() || outgoing.size() != points.size())
      throw invalid_input(
          detail::cat("tangents must have one value per point coordinate: points has ",
                      points.size(), " values, incoming tangents ", incoming.size(),
                      " and outgoing tangents ", outgoing.size()));
    detail::require_finite_points(points, dim, "points");
    detail::require_finite_points(incoming, dim, "incoming tangents");
    detail::require_finite_points(outgoing, dim, "outgoing tangents");
    const std::size_t nk = closed_ ? n + 1 : n;  // breakpoints
    std::vector<Real> x;
    if (options.keys.empty()) {
      for (std::size_t i = 0; i < nk; ++i) x.push_back(detail::from_int<Real>(i));
    } else {
      if (options.keys.size() != nk)
        throw invalid_input(
            detail::cat("keys has ", options.keys.size(), " values; ", n,
                        closed_ ? " points of a closed curve need " : " points need ", nk));
      detail::require_increasing(std::span<const Real>(options.keys), "keys");
      x = options.keys;
      for (std::size_t k = 0; k + 1 < x.size(); ++k)  // K6: a span of inf gave wrong values
        if (!detail::is_finite(Real(x[k + 1] - x[k])))
          throw invalid_input(detail::cat(
              "keys[", k, "] = ", x[k], " and keys[", k + 1, "] = ", x[k + 1],
              " are too far apart: the span between them, ", x[k + 1] - x[k], ", is not finite"));
    }
    if (closed_) {
      bool same = true;
      for (std::size_t c = 0; c < dim; ++c) same = same && points[c] == points[(n - 1) * dim + c];
      if (same)
        throw invalid_input(detail::cat("closed curve: points[", n - 1,
                                        "] repeats points[0]; give each point once, the closing "
                                        "segment is added"));
    }
    p_.assign(points.begin(), points.end());
    in_.assign(incoming.begin(), incoming.end());
    out_.assign(outgoing.begin(), outgoing.end());
    if (closed_) {
      for (std::size_t c = 0; c < dim; ++c) {
        p_.push_back(points[c]);
        in_.push_back(incoming[c]);
        out_.push_back(outgoing[c]);
      }
    }
    const std::size_t segs = nk - 1;
    detail::uninit_vector<Real> coef(segs * 4 * dim);  // every value written below
    const Real two(2), three(3);
    for (std::size_t k = 0; k < segs; ++k) {
      const Real h = x[k + 1] - x[k];
      for (std::size_t c = 0; c < dim; ++c) {
        const Real p0 = p_[k * dim + c], p1 = p_[(k + 1) * dim + c];
        const Real m0 = out_[k * dim + c], m1 = in_[(k + 1) * dim + c];
        const Real slope = (p1 - p0) / h;
        Real* a = coef.data() + k * 4 * dim + c;
        a[0] = p0;
        a[dim] = m0;
        const Real n2 = three * slope - two * m0 - m1, n3 = m0 + m1 - two * slope;
        a[2 * dim] = n2 / h;
        a[3 * dim] = n3 / (h * h);
        // K8's underflow half: a span so wide that a coefficient (~ dp / h^3) leaves the
        // normal range although the points and tangents are normal numbers
        if (detail::subnormal_nonzero(slope) || detail::quotient_underflowed(n2, a[2 * dim]) ||
            detail::quotient_underflowed(n3, a[3 * dim]))
          throw numerical_error(
              detail::cat("segment ", k, " from key ", x[k], " to ", x[k + 1], " (length ", h,
                          ") is so long for its change of position that its cubic coefficients "
                          "(~ dp / length^3) underflow the double range; rescale the keys"));
        for (std::size_t j = 0; j < 4; ++j)
          if (!detail::is_finite(a[j * dim]))
            throw numerical_error(detail::cat("segment ", k, " from key ", x[k], " to ", x[k + 1],
                                              " (length ", h,
                                              ") is too short: its coefficient of "
                                              "power ",
                                              j, " overflows"));
      }
    }
    ppoly<Real> r(std::move(x), std::move(coef), 4, dim);
    // the last key exactly, as every other (detail/ppoly.hpp)
    detail::pin_last_key(r, std::span<const Real>(p_).subspan(segs * dim, dim));
    return r;
  }

  std::size_t dim_;
  bool closed_;
  std::vector<Real> p_, in_, out_;  // per breakpoint, dim values each
  ppoly<Real> pieces_;
};

// Conversions (friends of the class, declared there: found by qualified lookup too).
template <scalar Real>
[[nodiscard]] ppoly<Real> to_ppoly(const hermite_spline<Real>& h) {
  return h.pieces_;
}

template <scalar Real>
[[nodiscard]] ppoly<Real> to_ppoly(hermite_spline<Real>&& h) noexcept {
  return std::move(h.pieces_);
}

}  // namespace splinekit
