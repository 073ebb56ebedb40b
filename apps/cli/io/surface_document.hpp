// SPDX-License-Identifier: MIT
#pragma once
// The JSON surface document (docs/surfaces.md), a versioned type beside the curve documents:
//   {"version": 1, "type": "bspline_surface", "degree": [p, q], "knots": [U, V],
//    "control_points": [[[x, y, z], ...], ...], "weights": [[w, ...], ...], "meta": {...}}
// rows along u, each row a list along v; with "weights" (same shape) it is a NURBS surface.
// Reading validates every field and names the bad one.

#include <splinekit/surface.hpp>
#include <variant>

#include "input.hpp"
#include "numbers.hpp"

namespace splinekit::cli {

/// The surface document format version this tool writes and reads.
inline constexpr int surface_document_version = 1;

/// Any surface a document can hold.
using surface = std::variant<bspline_surface<double>, nurbs_surface<double>>;

/// A surface and the optional free-form "meta" object, kept as given.
struct surface_document {
  surface shape;
  json_t meta;  ///< null when absent
};

/// True when the text is a JSON object whose "type" is a surface type ("bspline_surface" or
/// "nurbs_surface"), so a command that takes curves or surfaces can tell them apart.
[[nodiscard]] bool is_surface_document(const input& in);

/// Parses and validates a surface document.
/// @throws data_error  "NAME: field 'control_points[2]': has 3 points, but row 0 has 4", ...
[[nodiscard]] surface_document read_surface_document(const input& in);

/// The document of a surface ("version" first; "weights" for a NURBS surface).
[[nodiscard]] json_t surface_document_json(const surface& s, const json_t& meta = nullptr);

/// The dimension of the surface's points.
[[nodiscard]] std::size_t surface_dim(const surface& s);

}  // namespace splinekit::cli
