// SPDX-License-Identifier: MIT
// Quaternions and rotation splines: unit norm on random keys, keys returned exactly, constant
// angular velocity for evenly spaced rotations about one axis (closed form), slerp and squad
// against Shoemake's formulas written out here with sines and axis-angle (independent of the
// library's log/exp), the Catmull-Rom tangent at a key against its definition, C1 continuity
// of Catmull-Rom and Kochanek-Bartels, analytic derivatives against finite differences,
// times far from 0 and badly scaled, boundary policies, errors, and the camera rig.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <splinekit/bezier.hpp>
#include <splinekit/rotation.hpp>
#include <vector>

namespace sk = splinekit;
using ::testing::HasSubstr;
using quat = sk::quaternion<double>;
using sk::rotation_method;

namespace {

const rotation_method smooth_methods[] = {rotation_method::slerp, rotation_method::squad,
                                          rotation_method::catmull_rom,
                                          rotation_method::kochanek_bartels};

struct keyset {
  std::vector<double> t, q;
};

// n keys with random times (gaps in [0.2, 2] * scale, from `offset`) and random
// quaternions of random norm in [0.1, 10]; consecutive rotations differ by < ~100 degrees
keyset random_keys(unsigned seed, std::size_t n, double offset = 0, double scale = 1) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> gap(0.2, 2.0), c(-1, 1), nrm(0.1, 10);
  keyset k;
  double t = offset;
  quat prev{1, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const quat step = sk::from_axis_angle<double>({c(g), c(g), c(g) + 1e-3}, 1.7 * c(g));
    prev = sk::normalize(prev * step);
    const double s = nrm(g) * (i % 3 == 1 ? -1 : 1);  // some keys on the other hemisphere
    k.t.push_back(t);
    k.q.insert(k.q.end(), {s * prev.w, s * prev.x, s * prev.y, s * prev.z});
    t += gap(g) * scale;
  }
  return k;
}

double qdist(const quat& a, const quat& b) {
  return std::max(
      {std::fabs(a.w - b.w), std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}

// Independent pieces for the reference formulas: slerp by sines, log/exp by axis-angle.
quat slerp_sines(const quat& a, const quat& b, double h) {
  const double c = std::clamp(sk::dot(a, b), -1.0, 1.0), th = std::acos(c);
  if (th < 1e-12) return a;
  const double wa = std::sin((1 - h) * th) / std::sin(th), wb = std::sin(h * th) / std::sin(th);
  return {wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z};
}
std::array<double, 3> log_aa(const quat& q) {  // (angle / 2) axis
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s == 0) return {0, 0, 0};
  const double half = std::atan2(s, q.w);
  return {half * q.x / s, half * q.y / s, half * q.z / s};
}
quat exp_aa(const std::array<double, 3>& v) {
  const double th = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (th == 0) return {1, 0, 0, 0};
  const double s = std::sin(th) / th;
  return {std::cos(th), s * v[0], s * v[1], s * v[2]};
}

std::array<double, 3> sub(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double len(const std::array<double, 3>& a) { return std::hypot(a[0], a[1], a[2]); }

}  // namespace

TEST(quaternion, product_conjugate_rotate_matrix_and_axis_angle_agree) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> c(-1, 1);
  for (int it = 0; it < 200; ++it) {
    const quat q = sk::normalize(quat{c(g), c(g), c(g), c(g)});
    const std::array<double, 3> v{c(g), c(g), c(g)};
    const auto m = sk::to_matrix(q);
    const auto r = sk::rotate(q, v);
    const quat p = q * quat{0, v[0], v[1], v[2]} * sk::conjugate(q);  // q v q*
    for (std::size_t i = 0; i < 3; ++i) {
      const double mv = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
      EXPECT_NEAR(r[i], mv, 1e-15 * 8);  // a few roundings of O(1) terms
      EXPECT_NEAR(r[i], (i == 0 ? p.x : i == 1 ? p.y : p.z), 1e-15 * 8);
    }
    const quat back = sk::from_matrix(m);
    EXPECT_LT(std::min(qdist(back, q), qdist(back, -q)), 1e-15 * 8);
    const auto aa = sk::to_axis_angle(q);
    const quat again = sk::from_axis_angle(aa.axis, aa.angle);
    EXPECT_LT(std::min(qdist(again, q), qdist(again, -q)), 1e-15 * 8);
    EXPECT_LE(aa.angle, std::numbers::pi);
  }
}

TEST(quaternion, log_exp_are_inverse_down_to_tiny_angles_and_match_axis_angle) {
  for (double a : {2.5, 1.0, 0.3, 1e-3, 1e-8, 1e-150}) {
    const quat q = sk::from_axis_angle<double>({1, -2, 0.5}, a);
    const quat l = sk::log(q);
    const auto ref = log_aa(q);
    // relative to the angle: the series branch and the closed form agree to a few ulps
    EXPECT_NEAR(l.x, ref[0], 4e-16 * std::fabs(ref[0]) + 1e-300) << a;
    EXPECT_NEAR(l.y, ref[1], 4e-16 * std::fabs(ref[1]) + 1e-300) << a;
    const quat e = sk::exp(l);
    EXPECT_LT(qdist(e, q), 4e-16) << a;
    const quat e2 = exp_aa({l.x, l.y, l.z});
    EXPECT_LT(qdist(e, e2), 4e-16) << a;
  }
  EXPECT_EQ(sk::exp(quat{0, 0, 0, 0}), (quat{1, 0, 0, 0}));
}

TEST(quaternion, normalize_names_a_zero_or_non_finite_quaternion) {
  EXPECT_THAT(
      [] {
        (void)sk::normalize(quat{0, 0, 0, 0}, "keys[3]");
      },
      ::testing::ThrowsMessage<sk::invalid_input>(
          HasSubstr("keys[3] = (0, 0, 0, 0) has zero norm")));
  EXPECT_THROW((void)sk::normalize(quat{NAN, 0, 0, 1}), sk::invalid_input);
  EXPECT_THROW((void)sk::from_matrix<double>({1, 0, 0, 0, 1, 0, 0, 0, -1}), sk::invalid_input);
  EXPECT_THROW((void)sk::from_axis_angle<double>({0, 0, 0}, 1.0), sk::invalid_input);
  // tiny but non-zero norms normalize without underflow
  const quat t = sk::normalize(quat{1e-300, 0, 0, 1e-300});
  EXPECT_NEAR(sk::norm(t), 1.0, 2e-16);
}

TEST(rotation_spline, unit_norm_everywhere_on_random_keys) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const auto k = random_keys(seed, 2 + seed % 7);
    std::vector<double> tcb{0.3, -0.2};
    for (auto m : smooth_methods) {
      const sk::rotation_spline<double> r(k.t, k.q, m, std::span<const double>(tcb).first(1),
                                          std::span<const double>(tcb).subspan(1), {});
      const auto d = r.domain();
      for (int j = 0; j <= 200; ++j) {
        const double t = j == 200 ? d.hi : d.lo + (d.hi - d.lo) * j / 200.0;
        const quat q = r(t);
        // |q| = 1 to a few ulps: the result is divided by its norm (one rounding per
        // component), so 1e-15 (4.5 eps) bounds it
        EXPECT_NEAR(sk::norm(q), 1.0, 1e-15) << "seed " << seed << " t " << t;
      }
    }
  }
}

TEST(rotation_spline, returns_its_keys_exactly_and_the_keys_are_the_normalized_input) {
  for (unsigned seed = 100; seed < 130; ++seed) {
    const auto k = random_keys(seed, 5);
    for (auto m : smooth_methods) {
      const sk::rotation_spline<double> r(k.t, k.q, m);
      ASSERT_EQ(r.keys().size(), k.t.size());
      for (std::size_t i = 0; i < k.t.size(); ++i) {
        EXPECT_EQ(r(k.t[i]), r.keys()[i]) << "bit for bit at key " << i;
        const quat in{k.q[4 * i], k.q[4 * i + 1], k.q[4 * i + 2], k.q[4 * i + 3]};
        const double n = std::sqrt(sk::dot(in, in));
        const quat ref{in.w / n, in.x / n, in.y / n, in.z / n};
        // the key is +-input / |input|: to 1 ulp (hypot's norm against sqrt's)
        EXPECT_LE(std::min(qdist(r.keys()[i], ref), qdist(r.keys()[i], -ref)), 2.3e-16);
        if (i > 0) {
          EXPECT_GE(sk::dot(r.keys()[i - 1], r.keys()[i]), 0.0) << "hemisphere";
        }
      }
    }
  }
}

// Evenly spaced rotations about one axis: q_k = rotation by k phi about a at t0 + k h. Every
// method turns at the constant rate phi / h about a (slerp: by construction; squad: the
// intermediate points s_k equal q_k; Catmull-Rom: equal tangents, all w_i parallel), with no
// angular acceleration.
void expect_constant_rate(double t0, double h, double phi) {
  const std::array<double, 3> a{0.48, -0.6, 0.64};  // unit
  std::vector<double> t, q;
  for (int k = 0; k < 6; ++k) {
    const quat r = sk::from_axis_angle(a, k * phi);
    t.push_back(t0 + k * h);
    q.insert(q.end(), {r.w, r.x, r.y, r.z});
  }
  const double rate = phi / h;
  for (auto m : {rotation_method::slerp, rotation_method::squad, rotation_method::catmull_rom}) {
    const sk::rotation_spline<double> r(t, q, m);
    for (int j = 0; j <= 50; ++j) {
      const double tt = t0 + 5 * h * j / 50.0;
      for (auto f : {sk::rotation_frame::world, sk::rotation_frame::body}) {
        const auto w = r.angular_velocity(tt, f);
        const auto al = r.angular_acceleration(tt, f);
        // relative 1e-12: the keys are rounded rotations (eps), their logs lose eps / phi
        // and the jets add a few dozen roundings; nothing is differenced numerically
        for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(w[i], rate * a[i], 1e-12 * rate) << tt;
        // a zero acceleration to the same relative level (rate^2 / ... scale: rate / h)
        EXPECT_LT(len(al), 1e-10 * rate / h) << tt;
      }
      // and the orientation is the closed form rotation by rate (t - t0) about a
      const quat ref = sk::from_axis_angle(a, rate * (tt - t0));
      EXPECT_LT(std::min(qdist(r(tt), ref), qdist(r(tt), -ref)), 1e-13);
    }
  }
}

TEST(rotation_spline, evenly_spaced_rotations_about_one_axis_turn_at_a_constant_rate) {
  expect_constant_rate(0.0, 1.0, 0.7);
  expect_constant_rate(0.0, 0.25, 1.3);
}

TEST(rotation_spline, constant_rate_far_from_zero_and_badly_scaled) {
  expect_constant_rate(1e6, 0.5, 0.4);            // t ~ 1e6
  expect_constant_rate(0.0, 0x1p-20, 0.4);        // dt ~ 1e-6
  expect_constant_rate(1e6, 0x1p-20, 0.4);        // both (the times are exact doubles)
  expect_constant_rate(-3e-7, 0x1p-27 * 3, 0.2);  // dt ~ 2e-8
}

TEST(rotation_spline, slerp_matches_the_sine_formula) {
  for (unsigned seed = 200; seed < 230; ++seed) {
    const auto k = random_keys(seed, 4, seed * 10.0, 0.01 * seed);
    const sk::rotation_spline<double> r(k.t, k.q, rotation_method::slerp);
    const auto keys = r.keys();
    for (std::size_t i = 0; i + 1 < k.t.size(); ++i)
      for (double u : {0.1, 0.25, 0.5, 0.77, 0.999}) {
        const double t = k.t[i] + u * (k.t[i + 1] - k.t[i]);
        const double uu = (t - k.t[i]) / (k.t[i + 1] - k.t[i]);
        // 4e-15: acos near 1 loses digits of the angle; at these angles (> 1e-3) < 20 eps
        EXPECT_LT(qdist(r(t), slerp_sines(keys[i], keys[i + 1], uu)), 4e-15) << seed;
      }
  }
}

TEST(rotation_spline, squad_matches_shoemakes_formula) {
  for (unsigned seed = 300; seed < 330; ++seed) {
    const auto k = random_keys(seed, 6);
    const sk::rotation_spline<double> r(k.t, k.q, rotation_method::squad);
    const auto q = r.keys();
    const std::size_t n = q.size();
    // s_i = q_i exp(-(log(q_i^-1 q_{i+1}) + log(q_i^-1 q_{i-1})) / 4), s_0 = q_0, s_n = q_n
    std::vector<quat> s(q.begin(), q.end());
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const auto a = log_aa(sk::conjugate(q[i]) * q[i + 1]);
      const auto b = log_aa(sk::conjugate(q[i]) * q[i - 1]);
      s[i] = q[i] * exp_aa({-(a[0] + b[0]) / 4, -(a[1] + b[1]) / 4, -(a[2] + b[2]) / 4});
    }
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (double u : {0.1, 0.3, 0.5, 0.8}) {
        const double t = k.t[i] + u * (k.t[i + 1] - k.t[i]);
        const double uu = (t - k.t[i]) / (k.t[i + 1] - k.t[i]);
        // squad(u) = slerp(slerp(q_i, q_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1-u))
        const quat ref = slerp_sines(slerp_sines(q[i], q[i + 1], uu),
                                     slerp_sines(s[i], s[i + 1], uu), 2 * uu * (1 - uu));
        EXPECT_LT(qdist(r(t), ref), 1e-14) << "seed " << seed << " piece " << i;  // see slerp
      }
  }
}

TEST(rotation_spline, catmull_rom_tangent_at_a_key_is_the_log_chord_average) {
  for (unsigned seed = 400; seed < 430; ++seed) {
    const auto k = random_keys(seed, 5, -1e6, 1e-3 * seed);
    const sk::rotation_spline<double> r(k.t, k.q, rotation_method::catmull_rom);
    const auto q = r.keys();
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
      // body angular velocity = 2 (log(q_{i-1}^-1 q_i) + log(q_i^-1 q_{i+1})) / (t_{i+1} - t_{i-1})
      const auto a = log_aa(sk::conjugate(q[i - 1]) * q[i]);
      const auto b = log_aa(sk::conjugate(q[i]) * q[i + 1]);
      const double dt = k.t[i + 1] - k.t[i - 1];
      const auto w = r.angular_velocity(k.t[i], sk::rotation_frame::body);
      const std::array<double, 3> ref{2 * (a[0] + b[0]) / dt, 2 * (a[1] + b[1]) / dt,
                                      2 * (a[2] + b[2]) / dt};
      EXPECT_LT(len(sub(w, ref)), 1e-13 * len(ref)) << seed;  // a few dozen roundings
    }
  }
}

TEST(rotation_spline, catmull_rom_and_kochanek_bartels_with_c_zero_are_c1_at_keys) {
  for (unsigned seed = 500; seed < 540; ++seed) {
    const auto k = random_keys(seed, 6, 1e3, 0.5);
    const std::vector<double> ten{0.4, -0.3, 0.1, 0.0, 0.2, 0.5}, bias{-0.5, 0.2, 0.3, 0, 0.1, 0.0};
    const std::vector<double> cont{0.5, -0.4, 0.3, 0.2, -0.1, 0.0};
    for (int kb = 0; kb < 3; ++kb) {
      const sk::rotation_spline<double> r =
          kb == 0 ? sk::rotation_spline<double>(k.t, k.q, rotation_method::catmull_rom)
                  : sk::rotation_spline<double>(k.t, k.q, rotation_method::kochanek_bartels, ten,
                                                kb == 1 ? std::vector<double>{} : cont, bias);
      for (std::size_t i = 1; i + 1 < k.t.size(); ++i) {
        const double left = std::nextafter(k.t[i], -1e300);  // on the piece to the left
        const auto wl = r.angular_velocity(left), wr = r.angular_velocity(k.t[i]);
        const double scale = len(wr) + len(wl);
        if (kb < 2) {
          // C1: the pieces' velocities at the key agree; what separates the two samples is
          // the step of one ulp of t times the acceleration, plus rounding (1e-13 of the rate)
          const double step = (k.t[i] - left) * (len(r.angular_acceleration(left)) +
                                                 len(r.angular_acceleration(k.t[i])));
          EXPECT_LT(len(sub(wl, wr)), 2 * step + 1e-13 * scale) << "seed " << seed << " key " << i;
        } else if (cont[i] != 0) {
          // continuity != 0 breaks C1 on purpose (the incoming and outgoing tangents differ)
          EXPECT_GT(len(sub(wl, wr)), 1e-3 * scale) << "seed " << seed << " key " << i;
        }
      }
    }
  }
}

TEST(rotation_spline, kochanek_bartels_with_zero_tcb_is_catmull_rom) {
  for (unsigned seed = 600; seed < 620; ++seed) {
    const auto k = random_keys(seed, 5);
    const sk::rotation_spline<double> cr(k.t, k.q, rotation_method::catmull_rom);
    const std::vector<double> zero{0.0};
    const sk::rotation_spline<double> kb(k.t, k.q, rotation_method::kochanek_bartels, zero, zero,
                                         zero);
    for (int j = 0; j <= 40; ++j) {
      const double t = j == 40 ? k.t.back() : k.t.front() + (k.t.back() - k.t.front()) * j / 40.0;
      EXPECT_EQ(cr(t), kb(t));
      EXPECT_EQ(cr.angular_velocity(t), kb.angular_velocity(t));
    }
    // and tension 1 stops at every key (zero tangents)
    const std::vector<double> one{1.0};
    const sk::rotation_spline<double> still(k.t, k.q, rotation_method::kochanek_bartels, one);
    for (double t : k.t) EXPECT_LT(len(still.angular_velocity(t)), 1e-14);
  }
}

TEST(rotation_spline, analytic_derivatives_match_finite_differences) {
  for (unsigned seed = 700; seed < 720; ++seed) {
    const auto k = random_keys(seed, 5);
    for (auto m : smooth_methods) {
      const sk::rotation_spline<double> r(k.t, k.q, m, std::vector<double>{0.2},
                                          std::vector<double>{0.1}, std::vector<double>{-0.3});
      for (std::size_t i = 0; i + 1 < k.t.size(); ++i) {
        const double t = k.t[i] + 0.37 * (k.t[i + 1] - k.t[i]), h = 1e-5;
        for (auto f : {sk::rotation_frame::world, sk::rotation_frame::body}) {
          // central differences of q (omega = 2 q' q* or 2 q* q') and of omega: error
          // O(h^2 |q'''|) + O(eps / h), about 1e-10 here; tolerance 1e-7 of the scale
          const quat qp = r(t + h), qm = r(t - h), q0 = r(t);
          const quat d{(qp.w - qm.w) / (2 * h), (qp.x - qm.x) / (2 * h), (qp.y - qm.y) / (2 * h),
                       (qp.z - qm.z) / (2 * h)};
          const quat w =
              f == sk::rotation_frame::world ? d * sk::conjugate(q0) : sk::conjugate(q0) * d;
          const auto wa = r.angular_velocity(t, f);
          const std::array<double, 3> wf{2 * w.x, 2 * w.y, 2 * w.z};
          EXPECT_LT(len(sub(wa, wf)), 1e-7 * (1 + len(wa))) << "seed " << seed;
          const auto ap = r.angular_velocity(t + h, f), am = r.angular_velocity(t - h, f);
          const std::array<double, 3> af{(ap[0] - am[0]) / (2 * h), (ap[1] - am[1]) / (2 * h),
                                         (ap[2] - am[2]) / (2 * h)};
          const auto aa = r.angular_acceleration(t, f);
          EXPECT_LT(len(sub(aa, af)), 1e-6 * (1 + len(aa))) << "seed " << seed;
        }
      }
    }
  }
}

TEST(rotation_spline, batch_evaluation_is_the_point_evaluation) {
  const auto k = random_keys(9, 6);
  const sk::rotation_spline<double> r(k.t, k.q, rotation_method::squad);
  std::vector<double> ts;
  for (int j = 0; j < 100; ++j) ts.push_back(k.t.front() + (k.t.back() - k.t.front()) * j / 100.0);
  ts.push_back(k.t.back());
  std::vector<double> out(4 * ts.size());
  r.eval(ts, out);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const quat q = r(ts[i]);
    EXPECT_EQ(out[4 * i], q.w);
    EXPECT_EQ(out[4 * i + 3], q.z);
  }
  ts.push_back(k.t.back() + 1);
  out.resize(4 * ts.size());
  EXPECT_THAT([&] { r.eval(ts, out); },
              ::testing::ThrowsMessage<sk::out_of_domain>(HasSubstr("u[101] = ")));
  std::vector<double> small(3);
  EXPECT_THROW(r.eval(ts, small), sk::invalid_input);
}

TEST(rotation_spline, boundary_policies) {
  const auto k = random_keys(11, 4);
  const sk::rotation_spline<double> r(k.t, k.q, rotation_method::catmull_rom);
  const auto d = r.domain();
  EXPECT_THROW((void)r(d.hi + 1), sk::out_of_domain);
  EXPECT_THROW((void)r(NAN, sk::boundary::clamp), sk::out_of_domain);
  EXPECT_EQ(r(d.lo - 5, sk::boundary::clamp), r.keys().front());
  EXPECT_EQ(r(d.hi + 5, sk::boundary::clamp), r.keys().back());
  const double p = d.hi - d.lo;
  EXPECT_LT(qdist(r(d.lo + 0.3 * p + 2 * p, sk::boundary::periodic), r(d.lo + 0.3 * p)), 1e-13);
  const quat e = r(d.hi + 0.5, sk::boundary::extrapolate);
  EXPECT_NEAR(sk::norm(e), 1.0, 1e-15);
}

TEST(rotation_spline, bad_input_names_the_key) {
  const std::vector<double> t{0, 1, 2}, q{1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
  EXPECT_THAT([&] { sk::rotation_spline<double> r(t, q); },
              ::testing::ThrowsMessage<sk::invalid_input>(
                  HasSubstr("keys[1] = (0, 0, 0, 0) has zero norm")));
  const std::vector<double> t2{0, 1, 1}, q2{1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1};
  EXPECT_THAT([&] { sk::rotation_spline<double> r(t2, q2); },
              ::testing::ThrowsMessage<sk::invalid_input>(HasSubstr("t[2] = 1")));
  EXPECT_THROW(
      (sk::rotation_spline<double>(std::vector<double>{0}, std::vector<double>{1, 0, 0, 0})),
      sk::invalid_input);
  EXPECT_THROW((sk::rotation_spline<double>(t, std::vector<double>{1, 0, 0, 0})),
               sk::invalid_input);
  const std::vector<double> ok{1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1}, two{0.1, 0.2};
  EXPECT_THROW((sk::rotation_spline<double>(t, ok, rotation_method::kochanek_bartels, two)),
               sk::invalid_input);
  EXPECT_THROW((void)sk::parse_rotation_method("cubic"), sk::invalid_input);
  EXPECT_EQ(sk::parse_rotation_method("catmull-rom"), rotation_method::catmull_rom);
}

TEST(camera_rig, follows_the_rotation_minimizing_frames_of_a_helix_like_curve) {
  // a cubic Bezier in 3-D; the camera's x axis is the tangent at the samples
  const sk::bezier<double> c({0, 0, 0, 1, 0, 0.5, 1, 1, 1, 0, 1, 2}, 3);
  std::vector<double> u;
  for (int i = 0; i <= 10; ++i) u.push_back(i / 10.0);
  const auto rig = sk::camera_rig_from_frames(c, std::span<const double>(u));
  const auto frames = sk::rotation_minimizing_frames(c, std::span<const double>(u));
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto pose = rig(u[i]);
    const auto x = sk::rotate(pose.orientation, {1.0, 0.0, 0.0});
    const auto y = sk::rotate(pose.orientation, {0.0, 1.0, 0.0});
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(x[j], frames[i].tangent[j], 1e-14);  // from_matrix of an orthonormal frame
      EXPECT_NEAR(y[j], frames[i].normal[j], 1e-14);
      EXPECT_EQ(pose.position[j], c(u[i])[j]);
    }
  }
  // between samples the orientation stays a unit quaternion and x near the tangent
  const auto pose = rig(0.55);
  const auto x = sk::rotate(pose.orientation, {1.0, 0.0, 0.0});
  const auto d = c.derivative(0.55);
  const double n = std::hypot(d[0], d[1], d[2]);
  EXPECT_GT((x[0] * d[0] + x[1] * d[1] + x[2] * d[2]) / n, 0.999);
}
