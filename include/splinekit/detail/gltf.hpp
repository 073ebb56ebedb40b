// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind gltf.hpp: sampler validation, the conversions sampler -> form (STEP,
// LINEAR -> ppoly, CUBICSPLINE -> hermite_spline, rotations -> rotation_spline) and form ->
// sampler (exact for Hermite and C0 piecewise cubic data, otherwise sampled with a measured
// error).

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

inline const char* to_string(gltf_interpolation i) noexcept {
  return i == gltf_interpolation::step     ? "STEP"
         : i == gltf_interpolation::linear ? "LINEAR"
                                           : "CUBICSPLINE";
}

inline const char* to_string(gltf_path p) noexcept {
  switch (p) {
    case gltf_path::translation:
      return "translation";
    case gltf_path::rotation:
      return "rotation";
    case gltf_path::scale:
      return "scale";
    case gltf_path::weights:
      return "weights";
  }
  return "translation";
}

inline void validate(const gltf_sampler& s) {
  using detail::cat;
  const std::size_t want = s.path == gltf_path::rotation ? 4 : s.path == gltf_path::weights ? 0 : 3;
  if ((want != 0 && s.components != want) || s.components == 0)
    throw invalid_input(cat("a ", to_string(s.path), " sampler has ", want == 0 ? 1 : want,
                            want == 0 ? " or more" : "", " components, got ", s.components));
  const std::size_t n = s.input.size();
  const std::size_t least = s.interpolation == gltf_interpolation::step ? 1 : 2;
  if (n < least)
    throw invalid_input(
        cat("a ", to_string(s.interpolation), " sampler needs at least ", least, " keys, got ", n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.input[i]) || !(s.input[i] >= 0.0f))
      throw invalid_input(cat("input[", i, "] = ", s.input[i], " must be finite and >= 0"));
    if (i > 0 && !(s.input[i] > s.input[i - 1]))
      throw invalid_input(cat("input[", i, "] = ", s.input[i], " is not greater than input[", i - 1,
                              "] = ", s.input[i - 1], " (key times must increase)"));
  }
  const std::size_t groups = s.interpolation == gltf_interpolation::cubicspline ? 3 : 1;
  if (s.output.size() != n * groups * s.components)
    throw invalid_input(cat("output has ", s.output.size(), " values; expected ", n, " keys x ",
                            groups, " x ", s.components,
                            " components = ", n * groups * s.components));
  for (std::size_t i = 0; i < s.output.size(); ++i)
    if (!std::isfinite(s.output[i]))
      throw invalid_input(cat("output[", i, "] = ", s.output[i], " is not finite"));
  if (s.path == gltf_path::rotation)
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t at = (k * groups + (groups == 3 ? 1 : 0)) * 4;
      const float* q = s.output.data() + at;
      if (q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0)
        throw invalid_input(cat("output[", at, "..", at + 3, "]: the rotation of key ", k,
                                " is (0, 0, 0, 0), of zero norm"));
    }
}

namespace detail {

// group g (0: in-tangent, 1: value, 2: out-tangent for CUBICSPLINE; 0 otherwise) of every key
inline std::vector<double> gltf_group(const gltf_sampler& s, std::size_t g) {
  const std::size_t groups = s.interpolation == gltf_interpolation::cubicspline ? 3 : 1;
  std::vector<double> v;
  v.reserve(s.input.size() * s.components);
  // glTF stores rotations (x, y, z, w), scalar last; splinekit's quaternions are (w, x, y, z)
  const bool rotation = s.path == gltf_path::rotation && s.components == 4;
  for (std::size_t k = 0; k < s.input.size(); ++k)
    for (std::size_t c = 0; c < s.components; ++c)
      v.push_back(s.output[(k * groups + g) * s.components + (rotation ? (c + 3) % 4 : c)]);
  return v;
}

inline std::vector<double> gltf_times(const gltf_sampler& s) {
  return std::vector<double>(s.input.begin(), s.input.end());
}

inline void push_floats(std::vector<float>& out, std::span<const double> v) {
  for (const double x : v) out.push_back(static_cast<float>(x));
}

// glTF's cubic on [t_k, t_k + td] at s in [0, 1], component c, from double data
inline double gltf_hermite(double s, double td, double v0, double b0, double v1, double a1) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + td * (s3 - 2 * s2 + s) * b0 + (-2 * s3 + 3 * s2) * v1 +
         td * (s3 - s2) * a1;
}

// The written sampler's value at t (double arithmetic on its float data), for error checks.
inline std::vector<double> gltf_sampler_value(const gltf_sampler& s, double t) {
  const std::size_t n = s.input.size(), d = s.components;
  const auto it = std::upper_bound(s.input.begin(), s.input.end(), static_cast<float>(t),
                                   [](float a, float b) { return a < b; });
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s.input.begin() - 1, 0));
  k = std::min(k, n - 2);
  const double t0 = s.input[k], td = double(s.input[k + 1]) - t0, u = (t - t0) / td;
  std::vector<double> out(d);
  for (std::size_t c = 0; c < d; ++c) {
    if (s.interpolation == gltf_interpolation::cubicspline)
      out[c] = gltf_hermite(u, td, s.output[(3 * k + 1) * d + c], s.output[(3 * k + 2) * d + c],
                            s.output[(3 * k + 4) * d + c], s.output[(3 * k + 3) * d + c]);
    else
      out[c] = (1 - u) * s.output[k * d + c] + u * s.output[(k + 1) * d + c];
  }
  return out;
}

template <class Curve>
[[nodiscard]] gltf_written sample_curve(const Curve& c, gltf_path path, double tolerance) {
  const auto dom = c.domain();
  const std::size_t dim = c.dim();
  std::vector<double> bp;
  for (const double b : c.breakpoints()) bp.push_back(b);
  if (bp.size() < 2) bp = {dom.lo, dom.hi};
  gltf_written w;
  for (std::size_t m = 1;; m *= 2) {
    gltf_sampler s;
    s.interpolation = gltf_interpolation::cubicspline;
    s.path = path;
    s.components = dim;
    std::vector<double> times;
    for (std::size_t i = 0; i + 1 < bp.size(); ++i)
      for (std::size_t j = 0; j < m; ++j)
        times.push_back(bp[i] + (bp[i + 1] - bp[i]) * double(j) / double(m));
    times.push_back(bp.back());
    // float times must stay strictly increasing: drop keys that collapse
    std::vector<double> kept;
    for (const double t : times)
      if (kept.empty() || static_cast<float>(t) > static_cast<float>(kept.back()))
        kept.push_back(t);
    for (const double t : kept) {
      s.input.push_back(static_cast<float>(t));
      const double tf = s.input.back();
      const auto v = c(tf, boundary::clamp);  // a float time may round past the end
      const auto d = c.derivative(tf, 1, boundary::clamp);
      push_floats(s.output, d);  // in-tangent
      push_floats(s.output, v);
      push_floats(s.output, d);  // out-tangent
    }
    double err = 0;
    for (std::size_t k = 0; k + 1 < s.input.size(); ++k)
      for (int j = 1; j < 8; ++j) {
        const double t = s.input[k] + (double(s.input[k + 1]) - s.input[k]) * j / 8.0;
        if (!(t <= dom.hi)) continue;
        const auto exact = c(t);
        const auto got = gltf_sampler_value(s, t);
        double dist = 0;
        for (std::size_t q = 0; q < dim; ++q) dist += (exact[q] - got[q]) * (exact[q] - got[q]);
        err = std::max(err, std::sqrt(dist));
      }
    w.sampler = std::move(s);
    w.max_error = err;
    if (err <= tolerance || m >= 4096) return w;
  }
}

template <class Real>
[[nodiscard]] gltf_written ppoly_sampler(const ppoly<Real>& p, gltf_path path, double tolerance) {
  const std::size_t m = p.segments(), d = p.dim(), o = p.order();
  const auto x = p.breakpoints();
  const auto end_value = [&](std::size_t k, std::size_t c, int deriv) {
    const double h = x[k + 1] - x[k];
    double v = 0;
    for (std::size_t j = o; j-- > static_cast<std::size_t>(deriv);) {
      double f = 1;
      for (int r = 0; r < deriv; ++r) f *= double(j - static_cast<std::size_t>(r));
      v = v * h + f * p.coefficient(k, j, c);
    }
    return v;
  };
  // C0 to rounding: the end of piece k (Horner's sum of |a_j| h^j rounds on that scale)
  // against the start of piece k+1
  bool c0 = true;
  for (std::size_t k = 0; k + 1 < m && o > 1; ++k)
    for (std::size_t c = 0; c < d; ++c) {
      const double h = x[k + 1] - x[k];
      double scale = 0, hj = 1;
      for (std::size_t j = 0; j < o; ++j, hj *= h) scale += std::fabs(p.coefficient(k, j, c)) * hj;
      const double a = end_value(k, c, 0), b = p.coefficient(k + 1, 0, c);
      c0 = c0 && std::fabs(a - b) <= 16 * std::numeric_limits<double>::epsilon() *
                                         std::max({scale, std::fabs(b), 1e-300});
    }
  if (o > 4 || !c0) return sample_curve(p, path, tolerance);
  gltf_written w;
  w.exact = true;
  gltf_sampler& s = w.sampler;
  s.path = path;
  s.components = d;
  const bool tiny_last = o == 1 && x[m] == std::nextafter(x[m - 1], INFINITY);
  const std::size_t keys = tiny_last ? m : m + 1;
  for (std::size_t k = 0; k < keys; ++k) s.input.push_back(static_cast<float>(x[k]));
  for (std::size_t k = 0; k < keys; ++k) {
    const std::size_t piece = std::min(k, m - 1);
    const bool at_end = k == m;  // the value at the domain's end: the last piece's
    for (int g = 0; g < (o > 2 ? 3 : 1); ++g)
      for (std::size_t c = 0; c < d; ++c) {
        double v;
        if (o <= 2 || g == 1)
          v = at_end ? (o == 1 ? p.coefficient(piece, 0, c) : end_value(piece, c, 0))
                     : p.coefficient(piece, 0, c);
        else if (g == 0)  // in-tangent: the derivative arriving from the left piece
          v = k == 0 ? p.coefficient(0, 1, c) : end_value(k - 1, c, 1);
        else  // out-tangent: the derivative leaving into the right piece
          v = at_end ? end_value(piece, c, 1) : p.coefficient(piece, 1, c);
        s.output.push_back(static_cast<float>(v));
      }
  }
  s.interpolation = o == 1   ? gltf_interpolation::step
                    : o == 2 ? gltf_interpolation::linear
                             : gltf_interpolation::cubicspline;
  return w;
}

template <class R>
[[nodiscard]] double rotation_angle(const quaternion<R>& a, const quaternion<R>& b) {
  const quaternion<R> d = conjugate(a) * b;
  return 2 * std::atan2(std::hypot(d.x, d.y, d.z), std::fabs(d.w));
}

}  // namespace detail

inline std::variant<ppoly<double>, hermite_spline<double>> to_curve(const gltf_sampler& s) {
  validate(s);
  if (s.path == gltf_path::rotation)
    throw invalid_input("a rotation sampler is a rotation spline: use to_rotation");
  const std::size_t n = s.input.size(), d = s.components;
  std::vector<double> t = detail::gltf_times(s);
  if (s.interpolation == gltf_interpolation::cubicspline) {
    hermite_options<double> opt;
    opt.keys = t;
    return hermite_spline<double>(detail::gltf_group(s, 1), detail::gltf_group(s, 0),
                                  detail::gltf_group(s, 2), d, opt);
  }
  const std::vector<double> v = detail::gltf_group(s, 0);
  std::vector<double> coef;
  if (s.interpolation == gltf_interpolation::step) {
    // one constant piece per key; the last one ulp long, so that t_{n-1} has the last value
    t.push_back(std::nextafter(t.back(), INFINITY));
    coef = v;
    return ppoly<double>(t, coef, 1, d);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    for (std::size_t c = 0; c < d; ++c) coef.push_back(v[k * d + c]);
    for (std::size_t c = 0; c < d; ++c)
      coef.push_back((v[(k + 1) * d + c] - v[k * d + c]) / (t[k + 1] - t[k]));
  }
  return ppoly<double>(t, coef, 2, d);
}

inline rotation_spline<double> to_rotation(const gltf_sampler& s) {
  validate(s);
  if (s.path != gltf_path::rotation)
    throw invalid_input(detail::cat("a ", to_string(s.path), " sampler is a curve: use to_curve"));
  const std::vector<double> t = detail::gltf_times(s);
  if (s.interpolation == gltf_interpolation::cubicspline)
    return rotation_spline<double>::gltf_cubic(t, detail::gltf_group(s, 0),
                                               detail::gltf_group(s, 1), detail::gltf_group(s, 2));
  std::vector<double> tt = t, q = detail::gltf_group(s, 0);
  if (tt.size() == 1) {  // a single STEP key: constant
    tt.push_back(std::nextafter(tt[0], INFINITY));
    q.insert(q.end(), q.begin(), q.end());
  }
  return rotation_spline<double>(
      tt, q,
      s.interpolation == gltf_interpolation::step ? rotation_method::step : rotation_method::slerp);
}

template <class Curve>
gltf_written to_gltf_sampler(const Curve& c, gltf_path path, double tolerance) {
  if (path == gltf_path::rotation)
    throw invalid_input("a curve cannot be a rotation sampler: write a rotation_spline");
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw invalid_input(detail::cat("tolerance = ", tolerance, " must be positive and finite"));
  if (!(c.domain().lo >= 0))
    throw invalid_input(
        detail::cat("glTF key times are >= 0, but the domain starts at ", c.domain().lo));
  using C = std::remove_cvref_t<Curve>;
  if constexpr (std::is_same_v<C, hermite_spline<double>>) {
    gltf_written w;
    w.exact = true;
    gltf_sampler& s = w.sampler;
    s.interpolation = gltf_interpolation::cubicspline;
    s.path = path;
    s.components = c.dim();
    const auto keys = c.breakpoints();
    for (std::size_t k = 0; k < keys.size(); ++k) {
      s.input.push_back(static_cast<float>(keys[k]));
      detail::push_floats(s.output, c.incoming_tangent(k));
      detail::push_floats(s.output, c.point(k));
      detail::push_floats(s.output, c.outgoing_tangent(k));
    }
    return w;
  } else if constexpr (std::is_same_v<C, ppoly<double>>) {
    return detail::ppoly_sampler(c, path, tolerance);
  } else if constexpr (requires { to_ppoly(c); }) {
    if (c.degree() <= 3) return detail::ppoly_sampler(to_ppoly(c), path, tolerance);
    return detail::sample_curve(c, path, tolerance);
  } else {
    return detail::sample_curve(c, path, tolerance);
  }
}

inline gltf_written to_gltf_sampler(const rotation_spline<double>& r, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw invalid_input(detail::cat("tolerance = ", tolerance, " must be positive and finite"));
  if (!(r.domain().lo >= 0))
    throw invalid_input(
        detail::cat("glTF key times are >= 0, but the domain starts at ", r.domain().lo));
  gltf_written w;
  gltf_sampler& s = w.sampler;
  s.path = gltf_path::rotation;
  s.components = 4;
  const auto push = [&s](const quaternion<double>& q) {
    // glTF's order: (x, y, z, w), scalar last
    s.output.insert(s.output.end(), {static_cast<float>(q.x), static_cast<float>(q.y),
                                     static_cast<float>(q.z), static_cast<float>(q.w)});
  };
  const auto times = r.times();
  const rotation_method m = r.method();
  if (m == rotation_method::step || m == rotation_method::slerp ||
      m == rotation_method::gltf_cubic) {
    w.exact = true;
    s.interpolation = m == rotation_method::step    ? gltf_interpolation::step
                      : m == rotation_method::slerp ? gltf_interpolation::linear
                                                    : gltf_interpolation::cubicspline;
    const auto given = r.input_keys();
    for (std::size_t k = 0; k < times.size(); ++k) {
      // a single STEP key was read as two, one ulp apart: one float time
      if (!s.input.empty() && !(static_cast<float>(times[k]) > s.input.back())) continue;
      s.input.push_back(static_cast<float>(times[k]));
      if (m == rotation_method::gltf_cubic) push(r.in_tangents()[k]);
      // the keys as given when they are unit to float32 precision (exact round trips of
      // a file's data), else normalized (glTF requires unit rotations)
      push(std::fabs(norm(given[k]) - 1) <= 1e-6 ? given[k] : r.keys()[k]);
      if (m == rotation_method::gltf_cubic) push(r.out_tangents()[k]);
    }
    return w;
  }
  s.interpolation = gltf_interpolation::cubicspline;
  for (std::size_t steps = 1;; steps *= 2) {
    s.input.clear();
    s.output.clear();
    std::vector<double> ts;
    for (std::size_t i = 0; i + 1 < times.size(); ++i)
      for (std::size_t j = 0; j < steps; ++j)
        ts.push_back(times[i] + (times[i + 1] - times[i]) * double(j) / double(steps));
    ts.push_back(times.back());
    std::vector<float> tf;
    for (const double t : ts)
      if (tf.empty() || static_cast<float>(t) > tf.back()) tf.push_back(static_cast<float>(t));
    for (const float t : tf) {
      s.input.push_back(t);
      // the spline's own t is the float time: keys and derivatives where the sampler has them
      const double td = std::clamp<double>(t, r.domain().lo, r.domain().hi);
      const quaternion<double> d = r.derivative(td, 1);
      push(d);
      push(r(td));
      push(d);
    }
    const rotation_spline<double> back = to_rotation(s);
    double err = 0;
    for (std::size_t k = 0; k + 1 < tf.size(); ++k)
      for (int j = 1; j < 8; ++j) {
        const double t = tf[k] + (double(tf[k + 1]) - tf[k]) * j / 8.0;
        if (!r.domain().contains(t) || !back.domain().contains(t)) continue;
        err = std::max(err, detail::rotation_angle(r(t), back(t)));
      }
    w.max_error = err;
    if (err <= tolerance || steps >= 4096) return w;
  }
}

}  // namespace splinekit
