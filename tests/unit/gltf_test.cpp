// SPDX-License-Identifier: MIT
// glTF 2.0 samplers: each interpolation read into a splinekit form and compared with the
// specification's formula written out here (Appendix C: STEP holds, LINEAR lerps / slerps,
// CUBICSPLINE p = h00 v_k + t_d h10 b_k + h01 v_{k+1} + t_d h11 a_{k+1}), bit-exact round
// trips sampler -> form -> sampler, forms written as samplers (exact for Hermite and C0
// piecewise cubic data, within the tolerance when sampled), and the errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <splinekit/bspline.hpp>
#include <splinekit/gltf.hpp>
#include <splinekit/nurbs.hpp>
#include <vector>

namespace sk = splinekit;
using sk::gltf_interpolation;
using sk::gltf_path;
using ::testing::HasSubstr;

namespace {

// A random sampler: n keys from t0 with gaps in [0.05, 2] (float), values in [-5, 5]; rotations
// unit (and hemisphere-consistent, as glTF exporters write them) for LINEAR/STEP.
sk::gltf_sampler random_sampler(unsigned seed, gltf_interpolation ip, gltf_path path, std::size_t n,
                                std::size_t comps = 3, float t0 = 0) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> gap(0.05f, 2.0f), val(-5, 5), unit(-1, 1);
  sk::gltf_sampler s;
  s.interpolation = ip;
  s.path = path;
  s.components = path == gltf_path::rotation ? 4 : comps;
  float t = t0;
  std::vector<float> prev;
  for (std::size_t k = 0; k < n; ++k) {
    s.input.push_back(t);
    t += gap(g);
    for (int grp = 0; grp < (ip == gltf_interpolation::cubicspline ? 3 : 1); ++grp) {
      const bool value = ip != gltf_interpolation::cubicspline || grp == 1;
      std::vector<float> v(s.components);
      for (auto& x : v) x = path == gltf_path::rotation ? unit(g) : val(g);
      if (path == gltf_path::rotation && value) {
        const double nrm = std::hypot(std::hypot(v[0], v[1]), std::hypot(v[2], v[3]));
        for (auto& x : v) x = static_cast<float>(x / nrm);
        if (!prev.empty() && v[0] * prev[0] + v[1] * prev[1] + v[2] * prev[2] + v[3] * prev[3] < 0)
          for (auto& x : v) x = -x;
        prev = v;
      }
      s.output.insert(s.output.end(), v.begin(), v.end());
    }
  }
  return s;
}

std::vector<double> eval_curve(const std::variant<sk::ppoly<double>, sk::hermite_spline<double>>& c,
                               double t) {
  return std::visit([t](const auto& f) { return f(t); }, c);
}

// The spec's value at t, written independently of the library (double arithmetic).
std::vector<double> spec_value(const sk::gltf_sampler& s, double t) {
  const std::size_t n = s.input.size(), d = s.components;
  std::size_t k = 0;
  while (k + 1 < n && s.input[k + 1] <= t) ++k;
  std::vector<double> out(d);
  if (s.interpolation == gltf_interpolation::step || k + 1 == n) {
    const std::size_t g = s.interpolation == gltf_interpolation::cubicspline ? 3 : 1;
    for (std::size_t c = 0; c < d; ++c) out[c] = s.output[(k * g + (g == 3 ? 1 : 0)) * d + c];
    return out;
  }
  const double td = double(s.input[k + 1]) - s.input[k], u = (t - s.input[k]) / td;
  for (std::size_t c = 0; c < d; ++c) {
    if (s.interpolation == gltf_interpolation::linear) {
      out[c] = (1 - u) * s.output[k * d + c] + u * s.output[(k + 1) * d + c];
    } else {
      const double vk = s.output[(3 * k + 1) * d + c], bk = s.output[(3 * k + 2) * d + c];
      const double vk1 = s.output[(3 * k + 4) * d + c], ak1 = s.output[(3 * k + 3) * d + c];
      const double u2 = u * u, u3 = u2 * u;
      out[c] = (2 * u3 - 3 * u2 + 1) * vk + td * (u3 - 2 * u2 + u) * bk + (-2 * u3 + 3 * u2) * vk1 +
               td * (u3 - u2) * ak1;
    }
  }
  return out;
}

std::vector<double> probe_times(const sk::gltf_sampler& s) {
  std::vector<double> ts;
  for (std::size_t k = 0; k + 1 < s.input.size(); ++k)
    for (double f : {0.0, 0.13, 0.5, 0.77, 0.999})
      ts.push_back(s.input[k] + f * (s.input[k + 1] - s.input[k]));
  ts.push_back(s.input.back());
  return ts;
}

}  // namespace

TEST(gltf, cubicspline_is_a_hermite_spline_with_the_specs_tangent_scaling) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const float t0 = seed % 4 == 0 ? 1000.0f : 0.0f;  // far from 0 as well
    const bool weights = seed % 3 == 0;
    const auto s = random_sampler(seed, gltf_interpolation::cubicspline,
                                  weights ? gltf_path::weights : gltf_path::translation,
                                  2 + seed % 6, weights ? 1 + seed % 5 : 3, t0);
    const auto c = sk::to_curve(s);
    ASSERT_TRUE(std::holds_alternative<sk::hermite_spline<double>>(c));
    for (double t : probe_times(s)) {
      const auto got = eval_curve(c, t), want = spec_value(s, t);
      // same float data, two double evaluations of the same cubic: a few ulps of the terms
      // (|v|, td |b| <= 5 * 2): 1e-13 absolute
      for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_NEAR(got[i], want[i], 1e-13 * (1 + std::fabs(want[i])) * (t0 > 0 ? 1e3 : 1)) << seed;
    }
  }
}

TEST(gltf, a_tangent_scaled_twice_is_detected_by_the_reference) {
  // the reference formula is sensitive to the scaling: a sampler with key interval 2 and
  // tangent 1 rises by 2 h10(1/2) * 1 = 0.25 at the middle, not 0.125 or 0.5
  sk::gltf_sampler s;
  s.interpolation = gltf_interpolation::cubicspline;
  s.components = 1;
  s.path = gltf_path::weights;
  s.input = {0, 2};
  s.output = {0, 0, 1, 0, 0, 0};  // key 0: a, v, b = 0, 0, 1; key 1: 0, 0, 0
  const auto c = sk::to_curve(s);
  EXPECT_DOUBLE_EQ(eval_curve(c, 1.0)[0], 2 * 0.125 * 1.0);
}

TEST(gltf, linear_and_step_follow_the_spec) {
  for (unsigned seed = 50; seed < 80; ++seed) {
    for (auto ip : {gltf_interpolation::linear, gltf_interpolation::step}) {
      const auto s = random_sampler(seed, ip, gltf_path::scale,
                                    1 + seed % 7 + (ip == gltf_interpolation::linear));
      const auto c = sk::to_curve(s);
      for (double t : probe_times(s)) {
        const auto got = eval_curve(c, t), want = spec_value(s, t);
        for (std::size_t i = 0; i < got.size(); ++i)
          EXPECT_NEAR(got[i], want[i], 4e-15 * 5) << seed;  // lerp rounding of |v| <= 5
      }
      if (ip == gltf_interpolation::step) {
        // the last key's value exactly at the last time
        const auto last = eval_curve(c, s.input.back());
        for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(last[i], s.output[s.output.size() - 3 + i]);
      }
    }
  }
}

TEST(gltf, samplers_round_trip_through_forms_bit_for_bit) {
  for (unsigned seed = 100; seed < 140; ++seed)
    for (auto ip :
         {gltf_interpolation::step, gltf_interpolation::linear, gltf_interpolation::cubicspline}) {
      const auto s = random_sampler(seed, ip, gltf_path::translation, 2 + seed % 5);
      const auto w =
          std::visit([](const auto& f) { return sk::to_gltf_sampler(f, gltf_path::translation); },
                     sk::to_curve(s));
      EXPECT_TRUE(w.exact);
      EXPECT_EQ(w.sampler.interpolation, ip);
      EXPECT_EQ(w.sampler.input, s.input) << seed;
      EXPECT_EQ(w.sampler.output, s.output) << seed;
      const auto r = random_sampler(seed, ip, gltf_path::rotation, 2 + seed % 5);
      const auto wr = sk::to_gltf_sampler(sk::to_rotation(r));
      EXPECT_TRUE(wr.exact);
      EXPECT_EQ(wr.sampler.input, r.input) << seed;
      EXPECT_EQ(wr.sampler.output, r.output) << seed;
    }
}

TEST(gltf, rotation_linear_is_slerp_and_cubicspline_the_normalized_cubic) {
  for (unsigned seed = 200; seed < 230; ++seed) {
    const auto lin = random_sampler(seed, gltf_interpolation::linear, gltf_path::rotation, 4);
    const auto r = sk::to_rotation(lin);
    EXPECT_EQ(r.method(), sk::rotation_method::slerp);
    for (double t : probe_times(lin)) {
      std::size_t k = 0;
      while (k + 2 < lin.input.size() && lin.input[k + 1] <= t) ++k;
      const double u = (t - lin.input[k]) / (double(lin.input[k + 1]) - lin.input[k]);
      const float* a = &lin.output[4 * k];
      const float* b = &lin.output[4 * k + 4];
      // the spec's slerp by sines (keys hemisphere-consistent)
      double d = 0, na = 0, nb = 0;
      for (int i = 0; i < 4; ++i)
        d += double(a[i]) * b[i], na += double(a[i]) * a[i], nb += double(b[i]) * b[i];
      const double th = std::acos(std::min(1.0, d / std::sqrt(na * nb)));
      const auto q = r(t);
      const double qc[4] = {q.x, q.y, q.z, q.w};  // the file's order: (x, y, z, w)
      for (int i = 0; i < 4; ++i) {
        const double ref = th < 1e-9 ? a[i] / std::sqrt(na)
                                     : (std::sin((1 - u) * th) * a[i] / std::sqrt(na) +
                                        std::sin(u * th) * b[i] / std::sqrt(nb)) /
                                           std::sin(th);
        EXPECT_NEAR(qc[i], ref, 1e-13) << seed;  // acos of a float dot: ~1e-14 in the angle
      }
    }
    const auto cub = random_sampler(seed, gltf_interpolation::cubicspline, gltf_path::rotation, 4);
    const auto rc = sk::to_rotation(cub);
    for (double t : probe_times(cub)) {
      auto v = spec_value(cub, t);
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      const auto q = rc(t);
      // the file's order: (x, y, z, w)
      EXPECT_NEAR(q.x, v[0] / n, 1e-13 / std::min(1.0, n)) << seed;
      EXPECT_NEAR(q.w, v[3] / n, 1e-13 / std::min(1.0, n)) << seed;
    }
  }
}

TEST(gltf, cubic_forms_are_written_exactly_and_others_within_the_tolerance) {
  // a cubic B-spline: exact through its ppoly (values and end derivatives of each piece)
  const sk::bspline<double> b(3, {0, 0, 0, 0, 0.5, 1.25, 2, 2, 2, 2},
                              {0, 0, 1, 2, 2, -1, 3, 0, 4, 1, 5, 5}, 2);
  const auto w = sk::to_gltf_sampler(b, gltf_path::weights);
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.sampler.interpolation, gltf_interpolation::cubicspline);
  for (double t = 0; t <= 2; t += 0.01) {
    const auto got = spec_value(w.sampler, t), want = b(t);
    // float32 storage of values (|x| <= 5) and tangents: ~1e-6 relative
    for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(got[i], want[i], 2e-6 * 5) << t;
  }
  // a NURBS circle is not cubic: sampled until within 1e-5
  const auto circle = sk::nurbs<double>::circle({1, 2}, 3.0);
  const auto wc = sk::to_gltf_sampler(circle, gltf_path::weights, 1e-5);
  EXPECT_FALSE(wc.exact);
  EXPECT_LE(wc.max_error, 1e-5);
  double err = 0;  // measured independently at other points
  for (double t = 0.0005; t < 1; t += 0.00237) {
    const auto got = spec_value(wc.sampler, t), want = circle(t);
    err = std::max(err, std::hypot(got[0] - want[0], got[1] - want[1]));
  }
  EXPECT_LE(err, 1.5e-5);  // the 8 probes per step miss the exact maximum by a little
  // a Catmull-Rom rotation: sampled as CUBICSPLINE within 1e-5 rad
  const std::vector<double> t{0, 1, 2.5, 3},
      q{1, 0, 0, 0, 0.8, 0.6, 0, 0, 0.6, 0, 0.8, 0, 0, 0, 0, 1};
  const sk::rotation_spline<double> r(t, q, sk::rotation_method::catmull_rom);
  const auto wr = sk::to_gltf_sampler(r, 1e-5);
  EXPECT_LE(wr.max_error, 1e-5);
  const auto back = sk::to_rotation(wr.sampler);
  double aerr = 0;
  for (double tt = 0.001; tt < 3; tt += 0.0173) {
    const auto d = sk::conjugate(r(tt)) * back(tt);
    aerr = std::max(aerr, 2 * std::atan2(std::hypot(d.x, d.y, d.z), std::fabs(d.w)));
  }
  EXPECT_LE(aerr, 1.5e-5);
  EXPECT_THROW((void)sk::to_gltf_sampler(b, gltf_path::rotation), sk::invalid_input);
  EXPECT_THROW((void)sk::to_gltf_sampler(b, gltf_path::weights, 0.0), sk::invalid_input);
}

TEST(gltf, bad_samplers_name_the_value) {
  auto s = random_sampler(1, gltf_interpolation::linear, gltf_path::translation, 4);
  s.input[2] = s.input[1];
  EXPECT_THAT([&] { sk::validate(s); },
              ::testing::ThrowsMessage<sk::invalid_input>(HasSubstr("input[2] = ")));
  s = random_sampler(1, gltf_interpolation::linear, gltf_path::translation, 4);
  s.output.pop_back();
  EXPECT_THAT([&] { sk::validate(s); },
              ::testing::ThrowsMessage<sk::invalid_input>(HasSubstr("output has 11 values")));
  s = random_sampler(1, gltf_interpolation::linear, gltf_path::rotation, 3);
  for (int i = 4; i < 8; ++i) s.output[static_cast<std::size_t>(i)] = 0;
  EXPECT_THAT([&] { (void)sk::to_rotation(s); },
              ::testing::ThrowsMessage<sk::invalid_input>(HasSubstr("rotation of key 1")));
  s = random_sampler(1, gltf_interpolation::linear, gltf_path::translation, 3);
  s.input[0] = -1;
  EXPECT_THROW(sk::validate(s), sk::invalid_input);
  s = random_sampler(1, gltf_interpolation::linear, gltf_path::translation, 3);
  s.components = 4;
  EXPECT_THROW(sk::validate(s), sk::invalid_input);
  EXPECT_THROW(
      (void)sk::to_curve(random_sampler(1, gltf_interpolation::linear, gltf_path::rotation, 3)),
      sk::invalid_input);
}
