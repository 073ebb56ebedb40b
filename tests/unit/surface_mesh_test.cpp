// SPDX-License-Identifier: MIT
// surface_mesh.hpp: tessellation within the chord tolerance (dense surface samples against
// the triangles of their cell: an upper bound of their distance to the mesh), watertight
// closed meshes (Euler characteristic, every edge shared by two triangles), counts that
// scale as 1 / tolerance, normals, the writers' layout, and bad input. The writers are read
// back by meshio in tests/cli/test_mesh_readback.py.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <splinekit/splinekit.hpp>
#include <sstream>
#include <vector>

#include "test_build.hpp"

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using v3 = std::array<double, 3>;

v3 sub(const v3& a, const v3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const v3& a, const v3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
v3 cross(const v3& a, const v3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const v3& a) { return std::sqrt(dot(a, a)); }

double segment_distance(const v3& p, const v3& a, const v3& b) {
  const v3 ab = sub(b, a);
  const double L = dot(ab, ab);
  double t = L > 0 ? dot(sub(p, a), ab) / L : 0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(sub(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]}));
}
// The distance from p to the triangle abc (inside: to its plane; outside: to its edges).
double triangle_distance(const v3& p, const v3& a, const v3& b, const v3& c) {
  const v3 n = cross(sub(b, a), sub(c, a));
  const double nn = norm(n);
  double best =
      std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
  if (nn > 0) {
    const v3 m{n[0] / nn, n[1] / nn, n[2] / nn};
    const double h = dot(sub(p, a), m);
    const v3 q{p[0] - h * m[0], p[1] - h * m[1], p[2] - h * m[2]};
    const bool inside = dot(cross(sub(b, a), sub(q, a)), m) >= 0 &&
                        dot(cross(sub(c, b), sub(q, b)), m) >= 0 &&
                        dot(cross(sub(a, c), sub(q, c)), m) >= 0;
    if (inside) best = std::min(best, std::abs(h));
  }
  return best;
}

// The largest distance from a dense grid of surface points to the mesh, measured against
// the two triangles of the grid cell that holds each sample's (u, v) — an upper bound of the
// distance to the whole mesh (an unwelded mesh keeps the grid's order).
template <class S>
double max_sample_distance(const S& s, const sk::triangle_mesh<double>& m, int samples) {
  std::vector<double> us, vs;
  for (const auto& q : m.parameters) {
    if (us.empty() || q[0] > us.back()) us.push_back(q[0]);
    if (q[0] == m.parameters.front()[0]) vs.push_back(q[1]);
  }
  const std::size_t nv = vs.size();
  const auto du = s.domain_u(), dv = s.domain_v();
  double worst = 0;
  for (int a = 0; a <= samples; ++a)
    for (int b = 0; b <= samples; ++b) {
      const double u = du.lo + (du.hi - du.lo) * a / samples;
      const double v = dv.lo + (dv.hi - dv.lo) * b / samples;
      const std::size_t i = std::min<std::size_t>(
          std::upper_bound(us.begin(), us.end(), u) - us.begin() - 1, us.size() - 2);
      const std::size_t j =
          std::min<std::size_t>(std::upper_bound(vs.begin(), vs.end(), v) - vs.begin() - 1, nv - 2);
      const auto p = s(u, v);
      const v3 P{p[0], p[1], p[2]};
      const auto& V = m.vertices;
      const std::size_t k = i * nv + j;
      const double d = std::min(triangle_distance(P, V[k], V[k + nv], V[k + nv + 1]),
                                triangle_distance(P, V[k], V[k + nv + 1], V[k + 1]));
      worst = std::max(worst, d);
    }
  return worst;
}

// V - E + F, and whether every edge has exactly two triangles.
std::pair<long, bool> euler_and_closed(const sk::triangle_mesh<double>& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      auto a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++edges[{a, b}];
    }
  bool closed = true;
  for (const auto& [e, n] : edges) closed = closed && n == 2;
  return {static_cast<long>(m.vertices.size()) - static_cast<long>(edges.size()) +
              static_cast<long>(m.triangles.size()),
          closed};
}

TEST(SurfaceMesh, SphereWithinTheToleranceAtDenseSamples) {
  for (const double tol : {1e-1, 1e-2, 1e-3, 1e-4})
    for (const v3 c : {v3{0, 0, 0}, v3{1e6, 2e6, -1e6}}) {
      // 1e-4 (210k triangles, 160 samples each) only in optimized builds: minutes at -O0 ASan
      if (splinekit::test::sanitized && tol < 1e-3) continue;
      const auto s = sk::sphere_surface<double>(2.0, {c, {0, 1, 1}});
      const auto m = sk::tessellate(s, tol, {.normals = false, .weld = false});
      // The samples' own rounding at 1e6 (~1e-10) is far below every tolerance here.
      EXPECT_LE(max_sample_distance(s, m, 160), tol) << tol;
    }
}

TEST(SurfaceMesh, RandomSurfacesWithinTheTolerance) {
  std::mt19937 g(2026);
  std::uniform_real_distribution<double> P(-1, 1), W(0.5, 2);
  // under ASan/UBSan (-O0) half the surfaces: p = 1..3 against q = 1, 2 still run
  for (int trial = 0; trial < splinekit::test::random_trials(12, 2); ++trial) {
    const int p = 1 + trial % 3, q = 1 + (trial / 3) % 3;
    const std::size_t nu = static_cast<std::size_t>(p) + 2 + trial % 3,
                      nv = static_cast<std::size_t>(q) + 3;
    const double scale = trial % 2 ? 1e-4 : 1e4;  // badly scaled: the tolerance scales too
    std::vector<double> cp, w;
    for (std::size_t i = 0; i < nu; ++i)
      for (std::size_t j = 0; j < nv; ++j) {
        cp.insert(cp.end(), {scale * (double(i) + 0.4 * P(g)), scale * (double(j) + 0.4 * P(g)),
                             scale * P(g)});
        w.push_back(W(g));
      }
    const sk::nurbs_surface<double> s(sk::knot_vector<double>::clamped(nu, p),
                                      sk::knot_vector<double>::clamped(nv, q), cp, w, 3);
    for (const double rel : {1e-2, 1e-3}) {
      const double tol = rel * scale;
      const auto m = sk::tessellate(s, tol, {.normals = false, .weld = false});
      EXPECT_LE(max_sample_distance(s, m, 120), tol) << trial << " " << rel;
    }
  }
}

TEST(SurfaceMesh, ClosedSurfacesGiveWatertightMeshes) {
  const auto sphere = sk::sphere_surface<double>(1.0, {{1e6, 0, 0}});
  for (const double tol : {1e-2, 1e-4}) {
    const auto m = sk::tessellate(sphere, tol);
    const auto [chi, closed] = euler_and_closed(m);
    EXPECT_EQ(chi, 2) << tol;  // a sphere
    EXPECT_TRUE(closed);
  }
  const auto torus = sk::tessellate(sk::torus_surface<double>(3.0, 1.0), 1e-3);
  const auto [chi_t, closed_t] = euler_and_closed(torus);
  EXPECT_EQ(chi_t, 0);  // a torus
  EXPECT_TRUE(closed_t);
  // An open cylinder is an annulus (chi 0) with boundary edges; the cone adds its apex: a disc.
  const auto cyl = sk::tessellate(sk::cylinder_surface<double>(1.0, 2.0), 1e-3);
  const auto [chi_c, closed_c] = euler_and_closed(cyl);
  EXPECT_EQ(chi_c, 0);
  EXPECT_FALSE(closed_c);
  const auto cone = sk::tessellate(sk::cone_surface<double>(1.0, 2.0), 1e-3);
  EXPECT_EQ(euler_and_closed(cone).first, 1);
}

TEST(SurfaceMesh, TriangleCountsScaleAsOneOverTheTolerance) {
  // Chord error ~ h^2: a quarter of the tolerance halves h in both directions, 4x triangles.
  const auto s = sk::torus_surface<double>(3.0, 1.0);
  for (const double tol : {1e-2, 1e-3}) {
    const double a = static_cast<double>(sk::tessellate(s, tol).triangles.size());
    const double b = static_cast<double>(sk::tessellate(s, tol / 4).triangles.size());
    EXPECT_GT(b / a, 2.5) << tol;
    EXPECT_LT(b / a, 6.5) << tol;
  }
}

TEST(SurfaceMesh, NormalsAreTheSpheresRadialDirection) {
  const v3 c{-5, 1e6, 3};
  const auto m = sk::tessellate(sk::sphere_surface<double>(2.0, {c}), 1e-3);
  ASSERT_EQ(m.normals.size(), m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const v3 r = sub(m.vertices[i], c);
    const double cosine = dot(r, m.normals[i]) / norm(r);
    // Away from the poles Su x Sv is the outward normal to rounding (1e-9: the 1e6 offset);
    // at a pole it is taken a 1e-6 step inside the domain.
    const double v = m.parameters[i][1];
    EXPECT_GT(cosine, v > 1e-3 && v < 1 - 1e-3 ? 1 - 1e-9 : 1 - 1e-6) << v;
  }
}

TEST(SurfaceMesh, WritersLayout) {
  const auto m = sk::tessellate(sk::sphere_surface<double>(1.0), 5e-2);
  std::ostringstream obj, ply, stl;
  sk::write_obj(obj, m);
  sk::write_ply(ply, m);
  sk::write_stl(stl, m);
  EXPECT_EQ(stl.str().size(), 84 + 50 * m.triangles.size());
  auto count = [](const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
    return n;
  };
  EXPECT_EQ(count(obj.str(), "v "), m.vertices.size());
  EXPECT_EQ(count(obj.str(), "vn "), m.vertices.size());
  EXPECT_EQ(count(obj.str(), "f "), m.triangles.size());
  EXPECT_EQ(count(ply.str(), "3 "), m.triangles.size());
  EXPECT_THAT(ply.str(), HasSubstr("element vertex " + std::to_string(m.vertices.size())));
}

TEST(SurfaceMesh, BadInputNamesTheValue) {
  const auto s = sk::sphere_surface<double>(1.0);
  using E = sk::invalid_input;
  EXPECT_THAT([&] { (void)sk::tessellate(s, 0.0); },
              ThrowsMessage<E>(HasSubstr("chord_tolerance = 0 must be positive")));
  EXPECT_THAT([&] { (void)sk::tessellate(s, -1e-3); },
              ThrowsMessage<E>(HasSubstr("chord_tolerance = -0.001")));
  EXPECT_THAT([&] { (void)sk::tessellate(s, std::nan("")); },
              ThrowsMessage<E>(HasSubstr("chord_tolerance = nan")));
  const sk::bspline_surface<double> flat(sk::knot_vector<double>::clamped(2, 1),
                                         sk::knot_vector<double>::clamped(2, 1),
                                         {0, 0, 1, 0, 0, 1, 1, 1}, 2);
  EXPECT_THAT([&] { (void)sk::tessellate(flat, 1e-3); }, ThrowsMessage<E>(HasSubstr("dim = 2")));
  EXPECT_THAT([&] { (void)sk::tessellate(s, 1e-9, {.max_vertices = 1000}); },
              ThrowsMessage<sk::numerical_error>(HasSubstr("max_vertices = 1000")));
}

}  // namespace
