// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind quaternion.hpp: exp and log written once for a scalar S that is
// either Real or a second-order jet (value, d/dt, d2/dt2), so that rotation splines get
// their angular velocity and acceleration analytically (forward-mode differentiation of the
// very formulas that evaluate them), and the smooth functions of |v|^2 those formulas need.

#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>

namespace splinekit {

template <class Real>
struct quaternion;

namespace detail {

/// A truncated Taylor expansion in one variable: v + d1 e + d2 e^2 / 2 (value, first and
/// second derivative). The arithmetic is the product and quotient rule; functions go
/// through chain() with f, f', f''.
template <std::floating_point R>
struct jet {
  R v{}, d1{}, d2{};
  constexpr jet() = default;
  constexpr jet(R value) : v(value) {}  // NOLINT(google-explicit-constructor): a constant
  constexpr jet(R value, R first, R second) : v(value), d1(first), d2(second) {}

  friend constexpr jet operator+(const jet& a, const jet& b) {
    return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2};
  }
  friend constexpr jet operator-(const jet& a, const jet& b) {
    return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2};
  }
  friend constexpr jet operator-(const jet& a) { return {-a.v, -a.d1, -a.d2}; }
  friend constexpr jet operator*(const jet& a, const jet& b) {
    return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2 * a.d1 * b.d1 + a.v * b.d2};
  }
  friend constexpr jet operator/(const jet& a, const jet& b) {
    const R c = a.v / b.v;
    const R c1 = (a.d1 - c * b.d1) / b.v;
    return {c, c1, (a.d2 - 2 * c1 * b.d1 - c * b.d2) / b.v};
  }
};

template <class S>
struct jet_traits {
  using real = S;
  static constexpr bool is_jet = false;
};
template <class R>
struct jet_traits<jet<R>> {
  using real = R;
  static constexpr bool is_jet = true;
};

template <class S>
[[nodiscard]] constexpr auto value_of(const S& s) {
  if constexpr (jet_traits<S>::is_jet)
    return s.v;
  else
    return s;
}

/// f(a) for a function with f(a.v) = f[0], f' = f[1], f'' = f[2] (chain rule).
template <class S, class R>
[[nodiscard]] constexpr S chain(const S& a, const std::array<R, 3>& f) {
  if constexpr (jet_traits<S>::is_jet)
    return {f[0], f[1] * a.d1, f[2] * a.d1 * a.d1 + f[1] * a.d2};
  else
    return f[0];
}

// The smooth functions of x = |v|^2 >= 0 (no square root at 0, so their derivatives exist
// at the identity rotation). Below the switch points the Taylor series in x (alternating,
// terms decreasing: truncation below 1e-20, rounding a few ulps); above, the closed forms,
// whose cancellation there costs at most a factor ~20 of eps.

/// sum_k a_k x^k over `terms` terms and its first two derivatives (term by term); coef(k)
/// is called for k = 0, 1, ... in order.
template <std::floating_point R, class Coef>
[[nodiscard]] std::array<R, 3> power_series(R x, int terms, Coef coef) {
  R c0 = 0, c1 = 0, c2 = 0, xk = 1, prev = 0, prev2 = 0;  // x^k, x^(k-1), x^(k-2)
  for (int k = 0; k < terms; ++k) {
    const R a = coef(k);
    c0 += a * xk;
    c1 += R(k) * a * prev;
    c2 += R(k) * R(k - 1) * a * prev2;
    prev2 = prev;
    prev = xk;
    xk *= x;
  }
  return {c0, c1, c2};
}

/// cos(sqrt x) and its first two x-derivatives.
template <std::floating_point R>
[[nodiscard]] std::array<R, 3> cos_sqrt(R x) {
  if (x < R(1)) {
    // sum_k (-x)^k / (2k)!; 13 terms: 1/26! < 1e-26
    R fact = 1;
    return power_series(x, 13, [&fact](int k) {
      if (k > 0) fact *= R(2 * k - 1) * R(2 * k);
      return (k % 2 == 0 ? R(1) : R(-1)) / fact;
    });
  }
  const R r = std::sqrt(x);
  const R c = std::cos(r), s = std::sin(r) / r;
  const R s1 = (c - s) / (2 * x);
  return {c, -s / 2, -s1 / 2};
}

/// sin(sqrt x) / sqrt x and its first two x-derivatives.
template <std::floating_point R>
[[nodiscard]] std::array<R, 3> sinc_sqrt(R x) {
  if (x < R(1)) {
    // sum_k (-x)^k / (2k+1)!; 13 terms: 1/27! < 1e-28
    R fact = 1;
    return power_series(x, 13, [&fact](int k) {
      if (k > 0) fact *= R(2 * k) * R(2 * k + 1);
      return (k % 2 == 0 ? R(1) : R(-1)) / fact;
    });
  }
  const R r = std::sqrt(x);
  const R c = std::cos(r), s = std::sin(r) / r;
  const R s1 = (c - s) / (2 * x);
  return {s, s1, (-s / 2 - 3 * s1) / (2 * x)};
}

/// atan(sqrt z) / sqrt z and its first two z-derivatives (z >= 0).
template <std::floating_point R>
[[nodiscard]] std::array<R, 3> atan_sqrt_ratio(R z) {
  if (z < R(0.0625)) {
    // sum_k (-z)^k / (2k+1); 16 terms: 0.0625^16 < 1e-19 relative to the first
    return power_series(z, 16, [](int k) { return (k % 2 == 0 ? R(1) : R(-1)) / R(2 * k + 1); });
  }
  const R r = std::sqrt(z);
  const R t = std::atan(r) / r, g = R(1) / (R(1) + z);
  const R t1 = (g - t) / (2 * z);
  return {t, t1, (-g * g - 3 * t1) / (2 * z)};
}

template <std::floating_point R>
[[nodiscard]] std::array<R, 3> sqrt3(R a) {
  const R s = std::sqrt(a);
  return {s, R(1) / (2 * s), R(-1) / (4 * a * s)};
}

template <std::floating_point R>
[[nodiscard]] std::array<R, 3> atan3(R r) {
  const R g = R(1) / (R(1) + r * r);
  return {std::atan(r), g, -2 * r * g * g};
}

/// exp of the pure quaternion (0, x, y, z) of v (v.w ignored): (cos|v|, sinc|v| (x, y, z)).
template <class S>
[[nodiscard]] quaternion<S> exp_pure(const quaternion<S>& v) {
  const S x = v.x * v.x + v.y * v.y + v.z * v.z;
  const S c = chain(x, cos_sqrt(value_of(x)));
  const S s = chain(x, sinc_sqrt(value_of(x)));
  return {c, s * v.x, s * v.y, s * v.z};
}

/// log of q / |q|: (0, theta n) with theta = atan2(|(x, y, z)|, w).
template <class S>
[[nodiscard]] quaternion<S> log_unit(const quaternion<S>& q) {
  using R = typename jet_traits<S>::real;
  const S x = q.x * q.x + q.y * q.y + q.z * q.z;
  const R wv = value_of(q.w), xv = value_of(x);
  S f;
  if (wv > R(0) && wv * wv >= xv) {
    // theta / |v| = atan(|v| / w) / |v| = T(|v|^2 / w^2) / w, smooth at |v| = 0
    const S z = x / (q.w * q.w);
    f = chain(z, atan_sqrt_ratio(value_of(z))) / q.w;
  } else {
    // |v| >= |q| / sqrt 2 here: theta = pi/2 - atan(w / |v|)
    const S s = chain(x, sqrt3(xv));
    const S r = q.w / s;
    f = (S(std::numbers::pi_v<R> / 2) - chain(r, atan3(value_of(r)))) / s;
  }
  return {S(0), f * q.x, f * q.y, f * q.z};
}

template <class S, class R>
[[nodiscard]] quaternion<S> lift(const quaternion<R>& q) {
  return {S(q.w), S(q.x), S(q.y), S(q.z)};
}

}  // namespace detail

template <std::floating_point Real>
quaternion<Real> exp(const quaternion<Real>& v) {
  return detail::exp_pure(v);
}

template <std::floating_point Real>
quaternion<Real> log(const quaternion<Real>& q) {
  return detail::log_unit(q);
}

template <std::floating_point Real>
quaternion<Real> from_axis_angle(const std::array<Real, 3>& axis, Real angle) {
  const Real n = std::hypot(axis[0], axis[1], axis[2]);
  if (!std::isfinite(angle)) throw invalid_input(detail::cat("angle = ", angle, " is not finite"));
  if (!(n > Real(0)) || !std::isfinite(n))
    throw invalid_input(detail::cat("axis = (", axis[0], ", ", axis[1], ", ", axis[2],
                                    ") must be non-zero and finite"));
  const Real s = std::sin(angle / 2) / n;
  return {std::cos(angle / 2), s * axis[0], s * axis[1], s * axis[2]};
}

template <std::floating_point Real>
axis_angle<Real> to_axis_angle(const quaternion<Real>& q) {
  const Real sign = q.w < Real(0) ? Real(-1) : Real(1);
  const Real s = std::hypot(q.x, q.y, q.z);
  if (!(s > Real(0))) return {{Real(1), Real(0), Real(0)}, Real(0)};
  return {{sign * q.x / s, sign * q.y / s, sign * q.z / s}, 2 * std::atan2(s, sign * q.w)};
}

template <std::floating_point Real>
std::array<Real, 9> to_matrix(const quaternion<Real>& q) {
  const Real w = q.w, x = q.x, y = q.y, z = q.z;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

template <std::floating_point Real>
quaternion<Real> from_matrix(const std::array<Real, 9>& m) {
  for (std::size_t i = 0; i < 9; ++i)
    if (!std::isfinite(m[i]))
      throw invalid_input(detail::cat("matrix[", i, "] = ", m[i], " is not finite"));
  // R R^T = I and det R = 1, to 1e-6 (a looser check would accept a reflection's neighbours)
  Real worst = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      Real s = 0;
      for (std::size_t k = 0; k < 3; ++k) s += m[3 * i + k] * m[3 * j + k];
      worst = std::fmax(worst, std::fabs(s - (i == j ? Real(1) : Real(0))));
    }
  const Real det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                   m[2] * (m[3] * m[7] - m[4] * m[6]);
  if (!(worst <= Real(1e-6)) || !(det > Real(0)))
    throw invalid_input(
        detail::cat("matrix is no rotation: max |R R^T - I| = ", worst, ", det = ", det));
  const Real tr = m[0] + m[4] + m[8];
  quaternion<Real> q;
  if (tr >= m[0] && tr >= m[4] && tr >= m[8]) {
    const Real r = std::sqrt(1 + tr);
    q = {r / 2, (m[7] - m[5]) / (2 * r), (m[2] - m[6]) / (2 * r), (m[3] - m[1]) / (2 * r)};
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const Real r = std::sqrt(1 + m[0] - m[4] - m[8]);
    q = {(m[7] - m[5]) / (2 * r), r / 2, (m[1] + m[3]) / (2 * r), (m[2] + m[6]) / (2 * r)};
  } else if (m[4] >= m[8]) {
    const Real r = std::sqrt(1 - m[0] + m[4] - m[8]);
    q = {(m[2] - m[6]) / (2 * r), (m[1] + m[3]) / (2 * r), r / 2, (m[5] + m[7]) / (2 * r)};
  } else {
    const Real r = std::sqrt(1 - m[0] - m[4] + m[8]);
    q = {(m[3] - m[1]) / (2 * r), (m[2] + m[6]) / (2 * r), (m[5] + m[7]) / (2 * r), r / 2};
  }
  if (q.w < Real(0)) q = -q;
  return normalize(q, "from_matrix");
}

}  // namespace splinekit
