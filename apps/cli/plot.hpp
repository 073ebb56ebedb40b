// SPDX-License-Identifier: MIT
#pragma once
// Clean, labelled SVG pictures: a curve with its control polygon, the convex hulls of the
// active control points of each span, the knot positions on the curve, and optionally a panel
// with its basis functions; and the basis functions of a knot vector on their own.

#include <string>
#include <vector>

#include "io/document.hpp"

namespace splinekit::cli {

/// One curve of a picture.
struct plot_layer {
  curve shape;
  std::string label;            ///< legend text ("" for none)
  bool control_polygon = true;  ///< control polygon and points (B-spline, NURBS, Bézier)
  bool hull = true;             ///< convex hull of the active control points of each span
  bool knots = true;            ///< knot (breakpoint) positions on the curve
};

struct plot_options {
  std::string title;
  std::string subtitle;
  int width = 720;
  int height = 540;
  bool basis = false;  ///< add a panel with the first layer's basis functions
  bool knot_labels = true;
};

/// The SVG document of the layers (2-D: the first two coordinates; 1-D: the graph x(u)).
[[nodiscard]] std::string plot_svg(const std::vector<plot_layer>& layers, const plot_options& o);

/// All basis functions of degree p on `knots` (any multiplicities) over [t_0, t_m], the
/// domain [t_p, t_n] shaded; `highlight` >= 0 draws that one bold.
[[nodiscard]] std::string plot_basis_svg(const std::vector<double>& knots, int degree,
                                         int highlight, const std::string& title);

/// True when `output` names a PNG file (ends in ".png"): a picture then goes through
/// rsvg-convert, which is checked for first, before any work.
/// @throws usage_error  a .png output without rsvg-convert installed.
[[nodiscard]] bool png_output(const std::string& output);

/// Writes a picture: the SVG text to `output` (stdout for ""), or for `png` an SVG beside the
/// target converted by rsvg-convert and renamed into place (nothing left on failure).
/// @throws data_error  rsvg-convert failed.
void write_picture(const std::string& output, const std::string& svg, bool png);

}  // namespace splinekit::cli
