// SPDX-License-Identifier: MIT
#pragma once
// Tessellation of a 3-D bspline_surface or nurbs_surface into a triangle mesh within a chord
// tolerance, and the mesh writers: OBJ (text), STL (binary) and PLY (ascii). Algorithms in
// detail/surface_mesh.hpp.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <splinekit/error.hpp>
#include <splinekit/surface.hpp>
#include <string>
#include <vector>

namespace splinekit {

/// A triangle mesh: vertices, optional unit normals (one per vertex, empty if not asked for),
/// the (u, v) each vertex came from, and triangles as vertex indices, counter-clockwise
/// seen from the side Su x Sv points to.
template <std::floating_point Real>
struct triangle_mesh {
  std::vector<std::array<Real, 3>> vertices;
  std::vector<std::array<Real, 3>> normals;
  std::vector<std::array<Real, 2>> parameters;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Options of tessellate().
struct tessellation_options {
  /// Per-vertex normals Su x Sv (at a pole: the normal a small step inside the domain).
  bool normals = true;
  /// Merge coincident vertices (seams of closed surfaces, poles, collapsed edges) and drop
  /// the triangles that collapse, so a closed surface gives a closed (watertight) mesh.
  bool weld = true;
  /// The largest grid the refinement may reach (vertices before welding).
  std::size_t max_vertices = 4'000'000;
};

}  // namespace splinekit

#include <splinekit/detail/surface_mesh.hpp>

namespace splinekit {

/// A triangle mesh of s (dim 3) whose triangles deviate from the surface by at most
/// `chord_tolerance` at their check points.
///
/// How: the (u, v) domain is cut at every distinct knot into Bézier patches; each u-span
/// gets n_u equal steps and each v-span n_v, first from second-derivative estimates sampled
/// on the patch (chord error ~ h^2 |S''| / 8), then doubled, span by span, while a cell's
/// triangles miss the surface by more than the tolerance at one of their check points (edge
/// midpoints, centroids and the points halfway to them). Because a span's step count is the
/// same across the whole domain (the grid is the tensor product of the u and the v
/// parameters), neighbouring cells always share their edges: the mesh has no T-junctions and
/// no cracks, whatever the refinement. Each grid cell gives two triangles.
/// Guarantee: at every check point, |S(u, v) - mesh point at (u, v)| <= chord_tolerance, so
/// the distance from the surface there to the mesh is within it as well; between check
/// points the deviation is the second-order remainder the checks bound in practice.
/// Complexity: O(cells) evaluations, ~ area * curvature / tolerance cells.
/// @throws invalid_input  chord_tolerance <= 0 or not finite, s.dim() != 3.
/// @throws numerical_error  the grid would exceed options.max_vertices.
template <surface_form Surface, std::floating_point Real>
[[nodiscard]] triangle_mesh<Real> tessellate(const Surface& s, Real chord_tolerance,
                                             const tessellation_options& options = {}) {
  return detail::tessellate_grid(s, chord_tolerance, options);
}

/// Writes the mesh as Wavefront OBJ: "v x y z" (shortest round-trip decimals), "vn" when it
/// has normals, "f a//a b//b c//c" (1-based).
template <std::floating_point Real>
void write_obj(std::ostream& os, const triangle_mesh<Real>& m) {
  detail::write_obj_impl(os, m);
}
/// Writes the mesh as binary STL (80-byte header, facet normals from the triangles,
/// little-endian float32 coordinates: STL holds single precision only).
template <std::floating_point Real>
void write_stl(std::ostream& os, const triangle_mesh<Real>& m) {
  detail::write_stl_impl(os, m);
}
/// Writes the mesh as ASCII PLY 1.0: double x y z (and nx ny nz with normals), faces as
/// "3 a b c".
template <std::floating_point Real>
void write_ply(std::ostream& os, const triangle_mesh<Real>& m) {
  detail::write_ply_impl(os, m);
}

}  // namespace splinekit
