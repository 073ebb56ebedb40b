// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind surface_mesh.hpp: the conforming tensor grid of the tessellation,
// its verification and refinement (included by surface_mesh.hpp after triangle_mesh and
// tessellation_options), vertex welding and the OBJ/STL/PLY writers. Not API.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace splinekit {

namespace detail {

template <class Real>
using mesh_vec = std::array<Real, 3>;

template <std::floating_point Real>
[[nodiscard]] Real mesh_dist(const mesh_vec<Real>& a, const mesh_vec<Real>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/// The parameters of a grid: each span [b_k, b_{k+1}] cut into n[k] equal steps.
template <std::floating_point Real>
[[nodiscard]] std::vector<Real> grid_parameters(const std::vector<Real>& breaks,
                                                const std::vector<std::size_t>& n) {
  std::vector<Real> t;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k)
    for (std::size_t i = 0; i < n[k]; ++i)
      t.push_back(breaks[k] + (breaks[k + 1] - breaks[k]) * Real(i) / Real(n[k]));
  t.push_back(breaks.back());
  return t;
}

/// The point of a 3-D surface at (u, v).
template <class Surface, class Real>
[[nodiscard]] mesh_vec<Real> point_at(const Surface& s, Real u, Real v) {
  mesh_vec<Real> p;
  s.eval(u, v, std::span<Real>(p), 0, 0, boundary::clamp);
  return p;
}

/// The unit normal Su x Sv at (u, v); where it vanishes (a pole, a collapsed edge) the normal
/// a small step inside the domain; zero if that vanishes too.
template <class Surface, class Real>
[[nodiscard]] mesh_vec<Real> normal_at(const Surface& s, Real u, Real v) {
  const auto du = s.domain_u(), dv = s.domain_v();
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::array<Real, 12> d{};  // derivatives(n = 1): (0,0), (0,1), (1,0), (1,1)
    s.derivatives(u, v, 1, std::span<Real>(d), boundary::clamp);
    const mesh_vec<Real> su{d[6], d[7], d[8]}, sv{d[3], d[4], d[5]};
    const mesh_vec<Real> n{su[1] * sv[2] - su[2] * sv[1], su[2] * sv[0] - su[0] * sv[2],
                           su[0] * sv[1] - su[1] * sv[0]};
    const Real len = std::hypot(n[0], n[1], n[2]);
    const Real ref = std::hypot(su[0], su[1], su[2]) * std::hypot(sv[0], sv[1], sv[2]);
    if (len > Real(1e-10) * ref && len > Real(0)) return {n[0] / len, n[1] / len, n[2] / len};
    // Step towards the middle of the domain by a growing fraction of it.
    const Real f = attempt == 0 ? Real(1e-6) : (attempt == 1 ? Real(1e-4) : Real(1e-2));
    u += (du.lo + du.hi > 2 * u ? 1 : -1) * f * (du.hi - du.lo);
    v += (dv.lo + dv.hi > 2 * v ? 1 : -1) * f * (dv.hi - dv.lo);
  }
  return {0, 0, 0};
}

/// The largest |S(uv) - L(uv)| over the check points of the two triangles of a grid cell
/// (L: the triangle's linear interpolation of its corner points): the edge midpoints and the
/// centroids, the places where a quadratic deviation peaks.
template <class Surface, class Real>
[[nodiscard]] Real cell_deviation(const Surface& s, Real u0, Real u1, Real v0, Real v1,
                                  const mesh_vec<Real>& p00, const mesh_vec<Real>& p10,
                                  const mesh_vec<Real>& p01, const mesh_vec<Real>& p11) {
  // Triangles (00, 10, 11) and (00, 11, 01); check points in barycentric weights.
  struct check {
    Real a, b, c;
  };
  static constexpr check checks[] = {{0.5, 0.5, 0},     {0, 0.5, 0.5},
                                     {0.5, 0, 0.5},     {Real(1) / 3, Real(1) / 3, Real(1) / 3},
                                     {0.25, 0.25, 0.5}, {0.5, 0.25, 0.25},
                                     {0.25, 0.5, 0.25}};
  Real worst = 0;
  const std::array<Real, 2> q00{u0, v0}, q10{u1, v0}, q11{u1, v1}, q01{u0, v1};
  const std::array<std::array<const mesh_vec<Real>*, 3>, 2> P{
      {{&p00, &p10, &p11}, {&p00, &p11, &p01}}};
  const std::array<std::array<const std::array<Real, 2>*, 3>, 2> Q{
      {{&q00, &q10, &q11}, {&q00, &q11, &q01}}};
  for (int t = 0; t < 2; ++t)
    for (const auto& c : checks) {
      const Real u = c.a * (*Q[t][0])[0] + c.b * (*Q[t][1])[0] + c.c * (*Q[t][2])[0];
      const Real v = c.a * (*Q[t][0])[1] + c.b * (*Q[t][1])[1] + c.c * (*Q[t][2])[1];
      mesh_vec<Real> l;
      for (std::size_t k = 0; k < 3; ++k)
        l[k] = c.a * (*P[t][0])[k] + c.b * (*P[t][1])[k] + c.c * (*P[t][2])[k];
      worst = std::max(worst, mesh_dist(point_at(s, u, v), l));
    }
  return worst;
}

/// Merges vertices closer than eps (a hash grid of cell eps, the 27 neighbouring cells
/// searched), drops triangles that lose a vertex to a merge; keeps the first vertex's
/// normal and parameters.
template <std::floating_point Real>
void weld(triangle_mesh<Real>& m, Real eps) {
  struct key_hash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const noexcept {
      // unsigned arithmetic: the products wrap (a signed overflow would be undefined)
      const auto u = [](std::int64_t x) { return static_cast<std::uint64_t>(x); };
      return static_cast<std::size_t>((u(k[0]) * 73856093u) ^ (u(k[1]) * 19349663u) ^
                                      (u(k[2]) * 83492791u));
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>, key_hash> cells;
  std::vector<std::uint32_t> map(m.vertices.size());
  triangle_mesh<Real> out;
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& p = m.vertices[i];
    std::array<std::int64_t, 3> k;
    for (std::size_t c = 0; c < 3; ++c) k[c] = static_cast<std::int64_t>(std::floor(p[c] / eps));
    std::int64_t found = -1;
    for (int a = -1; a <= 1 && found < 0; ++a)
      for (int b = -1; b <= 1 && found < 0; ++b)
        for (int c = -1; c <= 1 && found < 0; ++c) {
          const auto it = cells.find({k[0] + a, k[1] + b, k[2] + c});
          if (it == cells.end()) continue;
          for (const std::uint32_t j : it->second)
            if (mesh_dist(out.vertices[j], p) <= eps) {
              found = j;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<std::int64_t>(out.vertices.size());
      out.vertices.push_back(p);
      if (!m.normals.empty()) out.normals.push_back(m.normals[i]);
      if (!m.parameters.empty()) out.parameters.push_back(m.parameters[i]);
      cells[k].push_back(static_cast<std::uint32_t>(found));
    }
    map[i] = static_cast<std::uint32_t>(found);
  }
  for (const auto& t : m.triangles) {
    const std::array<std::uint32_t, 3> r{map[t[0]], map[t[1]], map[t[2]]};
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) out.triangles.push_back(r);
  }
  m = std::move(out);
}

template <std::floating_point Real>
[[nodiscard]] std::string mesh_number(Real x) {
  return cat(x);
}

template <std::floating_point Real>
[[nodiscard]] mesh_vec<float> facet_normal(const triangle_mesh<Real>& m,
                                           const std::array<std::uint32_t, 3>& t) {
  const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
  const mesh_vec<Real> e{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
      f{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const mesh_vec<Real> n{e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2],
                         e[0] * f[1] - e[1] * f[0]};
  const Real len = std::hypot(n[0], n[1], n[2]);
  if (!(len > Real(0))) return {0, 0, 0};
  return {static_cast<float>(n[0] / len), static_cast<float>(n[1] / len),
          static_cast<float>(n[2] / len)};
}

template <class T>
void put_le(std::ostream& os, T x) {
  static_assert(std::endian::native == std::endian::little ||
                std::endian::native == std::endian::big);
  char b[sizeof(T)];
  std::memcpy(b, &x, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  os.write(b, sizeof(T));
}

template <class Surface, std::floating_point Real>
[[nodiscard]] triangle_mesh<Real> tessellate_grid(const Surface& s, Real chord_tolerance,
                                                  const tessellation_options& options) {
  if (!(chord_tolerance > Real(0)) || !std::isfinite(chord_tolerance))
    throw invalid_input(cat("chord_tolerance = ", chord_tolerance, " must be positive and finite"));
  if (s.dim() != 3)
    throw invalid_input(cat("tessellate needs a 3-D surface, this one has dim = ", s.dim()));
  const std::vector<Real> bu = s.knots_u().breakpoints(), bv = s.knots_v().breakpoints();
  const std::size_t su = bu.size() - 1, sv = bv.size() - 1;
  std::vector<std::size_t> nu(su, 1), nv(sv, 1);
  // Initial steps from sampled second derivatives: h <= sqrt(8 tol / |S''|), a margin of 2.
  for (std::size_t i = 0; i < su; ++i)
    for (std::size_t j = 0; j < sv; ++j) {
      Real muu = 0, mvv = 0, muv = 0;
      for (int a = 0; a <= 3; ++a)
        for (int b = 0; b <= 3; ++b) {
          const Real u = bu[i] + (bu[i + 1] - bu[i]) * Real(a) / 3;
          const Real v = bv[j] + (bv[j + 1] - bv[j]) * Real(b) / 3;
          std::array<Real, 27> d{};  // (n + 1)^2 * 3 for n = 2
          s.derivatives(u, v, 2, std::span<Real>(d), boundary::clamp);
          auto norm = [&](std::size_t ku, std::size_t kv) {
            const std::size_t o = (ku * 3 + kv) * 3;
            return std::hypot(d[o], d[o + 1], d[o + 2]);
          };
          muu = std::max(muu, norm(2, 0));
          mvv = std::max(mvv, norm(0, 2));
          muv = std::max(muv, norm(1, 1));
        }
      auto steps = [&](Real h, Real m2) {
        const Real n = std::ceil(h * std::sqrt((m2 + Real(1e-300)) / (4 * chord_tolerance)));
        return static_cast<std::size_t>(std::clamp(n, Real(1), Real(1 << 20)));
      };
      nu[i] = std::max(nu[i], steps(bu[i + 1] - bu[i], muu + muv));
      nv[j] = std::max(nv[j], steps(bv[j + 1] - bv[j], mvv + muv));
    }
  std::vector<Real> us, vs;
  std::vector<mesh_vec<Real>> P;
  auto too_big = [&] {
    std::size_t a = 1, b = 1;
    for (auto x : nu) a += x;
    for (auto x : nv) b += x;
    return a > options.max_vertices / b;
  };
  for (int round = 0;; ++round) {
    if (too_big())
      throw numerical_error(cat("tessellate: chord_tolerance = ", chord_tolerance,
                                " needs more than max_vertices = ", options.max_vertices,
                                " grid vertices"));
    us = grid_parameters(bu, nu);
    vs = grid_parameters(bv, nv);
    const std::size_t m = vs.size();
    P.assign(us.size() * m, mesh_vec<Real>{});
    for (std::size_t i = 0; i < us.size(); ++i)
      for (std::size_t j = 0; j < m; ++j) P[i * m + j] = point_at(s, us[i], vs[j]);
    std::vector<char> bad_u(su, 0), bad_v(sv, 0);
    bool any = false;
    for (std::size_t i = 0, ki = 0, ci = 0; i + 1 < us.size(); ++i) {
      for (std::size_t j = 0, kj = 0, cj = 0; j + 1 < m; ++j) {
        const Real dev =
            cell_deviation(s, us[i], us[i + 1], vs[j], vs[j + 1], P[i * m + j], P[(i + 1) * m + j],
                           P[i * m + j + 1], P[(i + 1) * m + j + 1]);
        if (dev > chord_tolerance) {
          bad_u[ki] = bad_v[kj] = 1;
          any = true;
        }
        if (++cj == nv[kj]) cj = 0, ++kj;
      }
      if (++ci == nu[ki]) ci = 0, ++ki;
    }
    if (!any) break;
    for (std::size_t k = 0; k < su; ++k)
      if (bad_u[k]) nu[k] *= 2;
    for (std::size_t k = 0; k < sv; ++k)
      if (bad_v[k]) nv[k] *= 2;
  }
  triangle_mesh<Real> mesh;
  const std::size_t m = vs.size();
  mesh.vertices = std::move(P);
  for (std::size_t i = 0; i < us.size(); ++i)
    for (std::size_t j = 0; j < m; ++j) {
      mesh.parameters.push_back({us[i], vs[j]});
      if (options.normals) mesh.normals.push_back(normal_at(s, us[i], vs[j]));
    }
  for (std::size_t i = 0; i + 1 < us.size(); ++i)
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const auto a = static_cast<std::uint32_t>(i * m + j),
                 b = static_cast<std::uint32_t>((i + 1) * m + j);
      mesh.triangles.push_back({a, b, b + 1});
      mesh.triangles.push_back({a, b + 1, a + 1});
    }
  if (options.weld) {
    Real size = 0;
    for (const auto& p : mesh.vertices)
      for (const Real x : p) size = std::max(size, std::abs(x));
    const Real eps = std::max(chord_tolerance * Real(1e-3),
                              Real(64) * std::numeric_limits<Real>::epsilon() * size);
    weld(mesh, eps);
  }
  return mesh;
}

template <std::floating_point Real>
void write_obj_impl(std::ostream& os, const triangle_mesh<Real>& m) {
  os << "# splinekit triangle mesh: " << m.vertices.size() << " vertices, " << m.triangles.size()
     << " triangles\n";
  for (const auto& p : m.vertices)
    os << "v " << mesh_number(p[0]) << ' ' << mesh_number(p[1]) << ' ' << mesh_number(p[2]) << '\n';
  for (const auto& n : m.normals)
    os << "vn " << mesh_number(n[0]) << ' ' << mesh_number(n[1]) << ' ' << mesh_number(n[2])
       << '\n';
  const bool with_n = !m.normals.empty();
  for (const auto& t : m.triangles) {
    os << 'f';
    for (const auto k : t) {
      os << ' ' << k + 1;
      if (with_n) os << "//" << k + 1;
    }
    os << '\n';
  }
}

template <std::floating_point Real>
void write_stl_impl(std::ostream& os, const triangle_mesh<Real>& m) {
  std::string header = "splinekit binary STL";
  header.resize(80, ' ');
  os.write(header.data(), 80);
  put_le(os, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    for (const float x : facet_normal(m, t)) put_le(os, x);
    for (const auto k : t)
      for (const Real x : m.vertices[k]) put_le(os, static_cast<float>(x));
    put_le(os, std::uint16_t{0});
  }
}

template <std::floating_point Real>
void write_ply_impl(std::ostream& os, const triangle_mesh<Real>& m) {
  const bool with_n = !m.normals.empty();
  os << "ply\nformat ascii 1.0\ncomment splinekit triangle mesh\nelement vertex "
     << m.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (with_n) os << "property double nx\nproperty double ny\nproperty double nz\n";
  os << "element face " << m.triangles.size()
     << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& p = m.vertices[i];
    os << mesh_number(p[0]) << ' ' << mesh_number(p[1]) << ' ' << mesh_number(p[2]);
    if (with_n)
      for (const Real x : m.normals[i]) os << ' ' << mesh_number(x);
    os << '\n';
  }
  for (const auto& t : m.triangles) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

}  // namespace detail
}  // namespace splinekit
