// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind rotation.hpp: key preparation (normalization, hemisphere), the
// per-piece data of each method (Shoemake's squad points, the Kochanek-Bartels tangents in
// the logarithm space and the cumulative Bezier form), and evaluation on a scalar that is a
// double or a jet, which gives angular velocity and acceleration analytically.

#include <algorithm>
#include <array>
#include <cmath>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/quaternion.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/frames.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <string_view>
#include <utility>
#include <vector>

namespace splinekit {

inline std::string_view to_string(rotation_method m) noexcept {
  switch (m) {
    case rotation_method::slerp:
      return "slerp";
    case rotation_method::squad:
      return "squad";
    case rotation_method::catmull_rom:
      return "catmull-rom";
    case rotation_method::kochanek_bartels:
      return "kochanek-bartels";
    case rotation_method::step:
      return "step";
    case rotation_method::gltf_cubic:
      return "gltf-cubic";
  }
  return "slerp";
}

inline rotation_method parse_rotation_method(std::string_view name) {
  for (const auto m :
       {rotation_method::slerp, rotation_method::squad, rotation_method::catmull_rom,
        rotation_method::kochanek_bartels, rotation_method::step, rotation_method::gltf_cubic})
    if (to_string(m) == name) return m;
  throw invalid_input(detail::cat("rotation method '", name,
                                  "' is unknown; expected slerp, squad, catmull-rom, "
                                  "kochanek-bartels, step or gltf-cubic"));
}

namespace detail {

/// Validated times and unit keys (4 values per key, w x y z), key i named keys[i].
template <std::floating_point Real>
void read_rotation_keys(std::span<const Real> times, std::span<const Real> q,
                        std::vector<Real>& t_out, std::vector<quaternion<Real>>& k_out,
                        std::vector<quaternion<Real>>& raw) {
  if (times.size() < 2)
    throw invalid_input(cat("a rotation spline needs at least 2 keys, got ", times.size()));
  require_increasing(times, "t");
  if (q.size() != 4 * times.size())
    throw invalid_input(
        cat("quaternions has ", q.size(), " values; expected 4 per key = ", 4 * times.size()));
  t_out.assign(times.begin(), times.end());
  k_out.resize(times.size());
  raw.resize(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    raw[i] = {q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]};
    k_out[i] = normalize(raw[i], cat("keys[", i, "]"));
  }
}

template <class S>
[[nodiscard]] S pow3(const S& a) {
  return a * a * a;
}

}  // namespace detail

template <std::floating_point Real>
rotation_spline<Real>::rotation_spline(std::span<const Real> times,
                                       std::span<const Real> quaternions, rotation_method method,
                                       std::span<const Real> tension,
                                       std::span<const Real> continuity, std::span<const Real> bias)
    : method_(method) {
  if (method == rotation_method::gltf_cubic)
    throw invalid_input(
        "rotation method gltf-cubic needs tangents: use rotation_spline::gltf_cubic");
  detail::read_rotation_keys(times, quaternions, times_, keys_, raw_);
  // neighbours on one hemisphere: the shorter arc between consecutive keys
  for (std::size_t i = 1; i < keys_.size(); ++i)
    if (dot(keys_[i - 1], keys_[i]) < Real(0)) {
      keys_[i] = -keys_[i];
      raw_[i] = -raw_[i];
    }
  if (method == rotation_method::kochanek_bartels) {
    tension_ = detail::broadcast(tension, times_.size(), "tension");
    continuity_ = detail::broadcast(continuity, times_.size(), "continuity");
    bias_ = detail::broadcast(bias, times_.size(), "bias");
  }
  build();
}

template <std::floating_point Real>
rotation_spline<Real> rotation_spline<Real>::gltf_cubic(std::span<const Real> times,
                                                        std::span<const Real> in_tangents,
                                                        std::span<const Real> values,
                                                        std::span<const Real> out_tangents) {
  rotation_spline r;
  r.method_ = rotation_method::gltf_cubic;
  detail::read_rotation_keys(times, values, r.times_, r.keys_, r.raw_);
  const std::size_t n = r.times_.size();
  const auto read = [n](std::span<const Real> v, std::string_view name) {
    if (v.size() != 4 * n)
      throw invalid_input(
          detail::cat(name, " has ", v.size(), " values; expected 4 per key = ", 4 * n));
    detail::require_finite(v, name);
    std::vector<quaternion<Real>> out(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = {v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]};
    return out;
  };
  // No hemisphere flips here: the component-wise cubic is not invariant under q -> -q of one
  // key, and the sampler's curve is the one to reproduce.
  r.in_ = read(in_tangents, "in_tangents");
  r.out_ = read(out_tangents, "out_tangents");
  return r;
}

template <std::floating_point Real>
void rotation_spline<Real>::build() {
  const std::size_t n = keys_.size(), pieces = n - 1;
  seg_.assign(3 * pieces, quaternion<Real>{Real(0), Real(0), Real(0), Real(0)});
  if (method_ == rotation_method::step) return;
  // d[i] = log(q_i* q_{i+1}): half the rotation vector from key i to key i+1, in the body
  // frame of either key (a rotation fixes its own axis)
  std::vector<quaternion<Real>> d(pieces);
  for (std::size_t i = 0; i < pieces; ++i) d[i] = log(conjugate(keys_[i]) * keys_[i + 1]);
  if (method_ == rotation_method::slerp) {
    for (std::size_t i = 0; i < pieces; ++i) seg_[3 * i] = d[i];
    return;
  }
  if (method_ == rotation_method::squad) {
    // Shoemake: s_i = q_i exp(-(log(q_i* q_{i+1}) + log(q_i* q_{i-1})) / 4), and
    // log(q_i* q_{i-1}) = -d[i-1]; s = q at both ends
    std::vector<quaternion<Real>> s(keys_);
    for (std::size_t i = 1; i + 1 < n; ++i) s[i] = keys_[i] * exp(Real(0.25) * (d[i - 1] - d[i]));
    for (std::size_t i = 0; i < pieces; ++i) {
      seg_[3 * i] = d[i];
      seg_[3 * i + 1] = s[i];
      seg_[3 * i + 2] = log(conjugate(s[i]) * s[i + 1]);
    }
    return;
  }
  // Catmull-Rom / Kochanek-Bartels: incoming and outgoing tangents of log q per unit time
  std::vector<quaternion<Real>> m_in(n), m_out(n);
  const bool kb = method_ == rotation_method::kochanek_bartels;
  for (std::size_t k = 0; k < n; ++k) {
    const Real tk = kb ? tension_[k] : Real(0), ck = kb ? continuity_[k] : Real(0),
               bk = kb ? bias_[k] : Real(0);
    if (k == 0 || k + 1 == n) {
      // open ends: the one-sided chord slope, scaled by the tension
      const std::size_t i = k == 0 ? 0 : pieces - 1;
      m_in[k] = m_out[k] = ((1 - tk) / (times_[i + 1] - times_[i])) * d[i];
      continue;
    }
    const Real hm = times_[k] - times_[k - 1], hp = times_[k + 1] - times_[k];
    const Real sum = hm + hp;
    m_in[k] = ((1 - tk) * (1 + bk) * (1 - ck) / sum) * d[k - 1] +
              ((1 - tk) * (1 - bk) * (1 + ck) / sum) * d[k];
    m_out[k] = ((1 - tk) * (1 + bk) * (1 + ck) / sum) * d[k - 1] +
               ((1 - tk) * (1 - bk) * (1 - ck) / sum) * d[k];
  }
  for (std::size_t i = 0; i < pieces; ++i) {
    const Real third = (times_[i + 1] - times_[i]) / 3;
    const quaternion<Real> w1 = third * m_out[i], w3 = third * m_in[i + 1];
    // Bezier control quaternions b1 = q_i exp(w1), b2 = q_{i+1} exp(-w3)
    const quaternion<Real> b1 = keys_[i] * exp(w1), b2 = keys_[i + 1] * exp(-w3);
    seg_[3 * i] = w1;
    seg_[3 * i + 1] = log(conjugate(b1) * b2);
    seg_[3 * i + 2] = w3;
  }
}

template <std::floating_point Real>
template <class S>
quaternion<S> rotation_spline<Real>::piece(std::size_t i, const S& t) const {
  using detail::lift;
  const Real h = times_[i + 1] - times_[i];
  const S u = (t - S(times_[i])) / S(h);
  const quaternion<S> qi = lift<S>(keys_[i]);
  switch (method_) {
    case rotation_method::step:
      return qi;
    case rotation_method::slerp:
      return qi * detail::exp_pure(u * lift<S>(seg_[3 * i]));
    case rotation_method::squad: {
      const quaternion<S> a = qi * detail::exp_pure(u * lift<S>(seg_[3 * i]));
      const quaternion<S> b =
          lift<S>(seg_[3 * i + 1]) * detail::exp_pure(u * lift<S>(seg_[3 * i + 2]));
      const S w = S(2) * u * (S(1) - u);
      return a * detail::exp_pure(w * detail::log_unit(conjugate(a) * b));
    }
    case rotation_method::gltf_cubic: {
      // glTF 2.0 (Appendix C): p = h00 v_k + t_d h10 b_k + h01 v_{k+1} + t_d h11 a_{k+1}
      const S u2 = u * u, u3 = u2 * u;
      const S h00 = S(2) * u3 - S(3) * u2 + S(1), h10 = u3 - S(2) * u2 + u,
              h01 = S(3) * u2 - S(2) * u3, h11 = u3 - u2;
      // on the values as given (a float32 unit quaternion is unit only to ~1e-7)
      const quaternion<S> p = h00 * lift<S>(raw_[i]) + (S(h) * h10) * lift<S>(out_[i]) +
                              h01 * lift<S>(raw_[i + 1]) + (S(h) * h11) * lift<S>(in_[i + 1]);
      const S n2 = dot(p, p);
      if (!(detail::value_of(n2) > Real(0)))
        throw numerical_error(
            detail::cat("gltf-cubic rotation: the cubic on the components is 0 "
                        "at t = ",
                        detail::value_of(t), " (no rotation)"));
      const S inv = S(1) / detail::chain(n2, detail::sqrt3(detail::value_of(n2)));
      return inv * p;
    }
    default: {
      // cumulative cubic Bezier form: B1 = 1 - (1-u)^3, B2 = 3u^2 - 2u^3, B3 = u^3
      const S b1 = S(1) - detail::pow3(S(1) - u), b3 = detail::pow3(u);
      const S b2 = u * u * (S(3) - S(2) * u);
      return qi * detail::exp_pure(b1 * lift<S>(seg_[3 * i])) *
             detail::exp_pure(b2 * lift<S>(seg_[3 * i + 1])) *
             detail::exp_pure(b3 * lift<S>(seg_[3 * i + 2]));
    }
  }
}

template <std::floating_point Real>
std::pair<std::size_t, Real> rotation_spline<Real>::locate(Real t, boundary b) const {
  const Real tm = detail::resolve_parameter(t, domain(), b);
  const auto it = std::upper_bound(times_.begin(), times_.end(), tm);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times_.begin() - 1, 0));
  return {std::min(k, times_.size() - 2), tm};
}

template <std::floating_point Real>
quaternion<Real> rotation_spline<Real>::operator()(Real t, boundary b) const {
  const auto [i, tm] = locate(t, b);
  // the keys themselves at the key times (and the step method's constant pieces)
  if (tm == times_[i]) return keys_[i];
  if (tm == times_.back() || (method_ == rotation_method::step && tm > times_.back()))
    return keys_.back();
  if (method_ == rotation_method::step) return keys_[i];
  const quaternion<Real> q = piece(i, tm);
  const Real n = norm(q);  // 1 to a few ulps; gltf_cubic is normalized inside already
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

template <std::floating_point Real>
void rotation_spline<Real>::eval(Real t, std::span<Real> out, boundary b) const {
  detail::require_output(out, 1, 4);
  const quaternion<Real> q = (*this)(t, b);
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}

template <std::floating_point Real>
void rotation_spline<Real>::eval(std::span<const Real> ts, std::span<Real> out, boundary b) const {
  detail::require_output(out, ts.size(), 4);
  const interval<Real> d = domain();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (!std::isfinite(ts[i]))
      throw out_of_domain(detail::cat("u[", i, "] = ", ts[i], " is not finite"));
    if (b == boundary::error && !d.contains(ts[i]))
      throw out_of_domain(
          detail::cat("u[", i, "] = ", ts[i], " is outside the domain [", d.lo, ", ", d.hi, "]"));
  }
  for (std::size_t i = 0; i < ts.size(); ++i) eval(ts[i], out.subspan(4 * i, 4), b);
}

template <std::floating_point Real>
std::array<quaternion<Real>, 3> rotation_spline<Real>::jets(Real t, boundary b) const {
  const auto [i, tm] = locate(t, b);
  using J = detail::jet<Real>;
  if (method_ == rotation_method::step) {
    const quaternion<Real> zero{Real(0), Real(0), Real(0), Real(0)};
    return {(*this)(t, b), zero, zero};
  }
  const quaternion<J> q = piece(i, J(tm, Real(1), Real(0)));
  return {quaternion<Real>{q.w.v, q.x.v, q.y.v, q.z.v},
          quaternion<Real>{q.w.d1, q.x.d1, q.y.d1, q.z.d1},
          quaternion<Real>{q.w.d2, q.x.d2, q.y.d2, q.z.d2}};
}

template <std::floating_point Real>
quaternion<Real> rotation_spline<Real>::derivative(Real t, int k, boundary b) const {
  if (k < 0 || k > 2)
    throw invalid_input(
        detail::cat("derivative order = ", k, " of a rotation spline must be 0, 1 or 2"));
  if (k == 0) return (*this)(t, b);
  return jets(t, b)[static_cast<std::size_t>(k)];
}

namespace detail {
// 2 vec(d q*) (world) or 2 vec(q* d) (body), for d = q' (angular velocity) or d = q''
// (acceleration: d/dt 2 q' q* = 2 q'' q* + 2 q' q'*, and q' q'* = |q'|^2 has no vector part)
template <class Real>
[[nodiscard]] std::array<Real, 3> frame_vector(const quaternion<Real>& q, const quaternion<Real>& d,
                                               rotation_frame f) {
  const quaternion<Real> p = f == rotation_frame::world ? d * conjugate(q) : conjugate(q) * d;
  return {2 * p.x, 2 * p.y, 2 * p.z};
}
}  // namespace detail

template <std::floating_point Real>
std::array<Real, 3> rotation_spline<Real>::angular_velocity(Real t, rotation_frame f,
                                                            boundary b) const {
  const auto j = jets(t, b);
  return detail::frame_vector(j[0], j[1], f);
}

template <std::floating_point Real>
std::array<Real, 3> rotation_spline<Real>::angular_acceleration(Real t, rotation_frame f,
                                                                boundary b) const {
  const auto j = jets(t, b);
  return detail::frame_vector(j[0], j[2], f);
}

template <curve_form Curve>
camera_rig<Curve, curve_real_t<Curve>> camera_rig_from_frames(
    const Curve& c, std::span<const curve_real_t<Curve>> u, rotation_method method) {
  using Real = curve_real_t<Curve>;
  if (c.dim() != 3)
    throw invalid_input(
        detail::cat("camera_rig_from_frames needs a 3-D curve, got dim = ", c.dim()));
  const auto frames = rotation_minimizing_frames(c, u);
  std::vector<Real> q;
  q.reserve(4 * frames.size());
  for (const auto& f : frames) {
    // columns: tangent, normal, binormal (the camera's x, y, z)
    const std::array<Real, 9> m{f.tangent[0], f.normal[0], f.binormal[0],
                                f.tangent[1], f.normal[1], f.binormal[1],
                                f.tangent[2], f.normal[2], f.binormal[2]};
    const quaternion<Real> r = from_matrix(m);
    q.insert(q.end(), {r.w, r.x, r.y, r.z});
  }
  return camera_rig<Curve, Real>(c, rotation_spline<Real>(u, q, method));
}

}  // namespace splinekit
