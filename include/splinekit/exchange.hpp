// SPDX-License-Identifier: MIT
#pragma once
// CAD curve exchange: B-spline and NURBS curves written to and read from STEP (ISO 10303-21,
// B_SPLINE_CURVE_WITH_KNOTS and the rational complex entity), IGES (entity 126), DXF (SPLINE),
// and imported from SVG path data (every command, arcs exactly as rational quadratics).
// docs/exchange.md has the knot conventions, what each reader accepts and the independent
// checks (OpenCASCADE, ezdxf).
//
// Readers are strict: malformed input, an unsupported entity or a curve that breaks a rule
// throws invalid_input naming the entity (#id), record, line or column, and the message lists
// the unsupported entity types; a reader never returns a partial result. Writers print every
// number with the shortest text that reads back to the same double, so write-then-read is
// exact.

#include <cstddef>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/nurbs.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace splinekit {

/// One curve as the exchange formats store it: the degree, the full knot vector
/// (n + degree + 1 values, as IGES 126 and DXF; STEP's distinct knots and multiplicities are
/// expanded), n Cartesian control points (dim values each) and n weights (empty: polynomial).
struct exchange_curve {
  int degree = 0;
  std::vector<double> knots;
  std::vector<double> control_points;
  std::vector<double> weights;  ///< empty for a polynomial curve
  std::size_t dim = 0;
  bool closed = false;  ///< the file's closed flag (informative; knots and points define it)
  std::string name;     ///< STEP name, IGES label, DXF layer ("" if none)

  [[nodiscard]] bool rational() const noexcept { return !weights.empty(); }
  [[nodiscard]] std::size_t size() const noexcept {
    return dim == 0 ? 0 : control_points.size() / dim;
  }
};

/// The exchange record of a B-spline / NURBS curve (exact copies of knots, points, weights).
[[nodiscard]] inline exchange_curve to_exchange(const bspline<double>& c);
[[nodiscard]] inline exchange_curve to_exchange(const nurbs<double>& c);

/// The library form of a record: a nurbs when it has weights, else a bspline.
/// @throws invalid_input  when counts, knots or weights break the forms' rules.
[[nodiscard]] inline std::variant<bspline<double>, nurbs<double>> to_form(const exchange_curve& c);

/// Checks a record (dimension, counts, finite values, positive weights, the knot rules).
/// @throws invalid_input  naming `where` and the bad value.
inline void validate_exchange_curve(const exchange_curve& c, std::string_view where);

// --- STEP (ISO 10303-21, AP214) ---------------------------------------------------------------

/// A Part 21 file with the curves in a GEOMETRIC_CURVE_SET of a
/// GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION and a minimal AP214 product chain
/// (what OpenCASCADE's default reader transfers). Points are written in 3-D, z = 0 for 2-D
/// curves (OpenCASCADE transfers no 2-D wireframe curve), so they read back as 3-D.
[[nodiscard]] inline std::string write_step(std::span<const exchange_curve> curves,
                                            std::string_view file_name = "splinekit.stp");

/// Every B_SPLINE_CURVE_WITH_KNOTS (simple, or inside a complex instance with
/// RATIONAL_B_SPLINE_CURVE) of the DATA section, in order of instance number.
/// @throws invalid_input  malformed text ("line 12, column 5: ..."), a bad or dangling
///         reference ("#12: ..."), unsupported curve entities (listed), no curve at all.
[[nodiscard]] inline std::vector<exchange_curve> read_step(std::string_view text);

// --- IGES 5.3 ---------------------------------------------------------------------------------

/// A fixed-column IGES file (S, G, D, P, T sections) with one entity 126 per curve; 2-D
/// curves are written planar (z = 0, normal (0, 0, 1)).
[[nodiscard]] inline std::string write_iges(std::span<const exchange_curve> curves,
                                            std::string_view file_name = "splinekit.igs");

/// Every entity 126 in directory order. A planar curve with normal (0, 0, 1) whose z are all
/// 0 reads as 2-D; all other curves as 3-D. Entities 0, 314, 402, 406 are skipped.
/// @throws invalid_input  naming the record ("P record 7: ...", "D entry 3: ...") or listing
///         the unsupported entity types.
[[nodiscard]] inline std::vector<exchange_curve> read_iges(std::string_view text);

// --- DXF (R2000 and later) --------------------------------------------------------------------

/// A minimal R2000 (AC1015) DXF file with one SPLINE per curve (codes 70 flags, 71 degree,
/// 72/73 counts, 40 knots, 41 weights, 10/20/30 control points); 2-D curves are planar.
[[nodiscard]] inline std::string write_dxf(std::span<const exchange_curve> curves);

/// Every SPLINE of the ENTITIES section, in order. A planar spline with all z = 0 reads as
/// 2-D. @throws invalid_input  naming the line, or listing unsupported entity types.
[[nodiscard]] inline std::vector<exchange_curve> read_dxf(std::string_view text);

// --- SVG path import ----------------------------------------------------------------------------

/// The curves of an SVG path's `d` attribute, one per subpath (2-D, SVG's y-down user
/// coordinates kept): lines, quadratic and cubic Béziers as polynomial pieces, elliptical arcs
/// as rational quadratics split at <= 90 degrees; all pieces raised to the subpath's highest
/// degree and joined at integer knots 0, 1, ..., one span per segment.
/// @throws invalid_input  naming the column (1-based) and the command.
[[nodiscard]] inline std::vector<exchange_curve> read_svg_path(std::string_view d);

/// The curves of every <path> element of an SVG file, in document order.
/// @throws invalid_input  for a file without paths or with `transform` attributes.
[[nodiscard]] inline std::vector<exchange_curve> read_svg(std::string_view text);

}  // namespace splinekit

#include <splinekit/detail/exchange_common.hpp>
#include <splinekit/detail/exchange_dxf.hpp>
#include <splinekit/detail/exchange_iges.hpp>
#include <splinekit/detail/exchange_step.hpp>
#include <splinekit/detail/exchange_svg.hpp>
