// SPDX-License-Identifier: MIT
#pragma once
// What the CAD commands (reverse, subcurve, join, transform, offset, extend, continuity,
// reduce-degree, arc, ellipse) share: --continuity, the matrix and point options, and the
// curve as a B-spline or NURBS for the edits that need knots.

#include <fmt/format.h>

#include <splinekit/convert.hpp>
#include <splinekit/curve_edit.hpp>
#include <string>
#include <variant>
#include <vector>

#include "common.hpp"

namespace splinekit::cli {

/// Adds `--continuity c0|g1|c1|c2` (the allowed subset, default `def`).
inline void add_continuity_option(CLI::App* sub, std::string& target,
                                  std::vector<std::string> allowed, const std::string& what) {
  sub->add_option("--continuity,-c", target, what)
      ->check(CLI::IsMember(std::move(allowed)))
      ->type_name("C");
}

[[nodiscard]] inline continuity parse_continuity(const std::string& c) {
  return c == "c0"   ? continuity::c0
         : c == "g1" ? continuity::g1
         : c == "c1" ? continuity::c1
                     : continuity::c2;
}

/// "a,b,c;d,e,f;..." as rows of numbers.
/// @throws usage_error  a bad number (named by its row and position) or an empty row.
[[nodiscard]] inline std::vector<std::vector<double>> parse_matrix(const std::string& text) {
  std::vector<std::vector<double>> rows;
  const auto parts = split(text, ';');
  for (std::size_t i = 0; i < parts.size(); ++i)
    rows.push_back(parse_option_list<double>(parts[i], fmt::format("--matrix row {}", i)));
  return rows;
}

/// A point "x,y,..." with `dim` coordinates (0: any).
[[nodiscard]] inline std::vector<double> parse_point(const std::string& text,
                                                     const std::string& option, std::size_t dim) {
  auto p = parse_option_list<double>(text, option);
  if (dim != 0 && p.size() != dim)
    throw usage_error(
        fmt::format("{} {}: expected {} coordinates, got {}", option, text, dim, p.size()));
  return p;
}

/// The curve as a B-spline: Bézier and ppoly forms convert exactly; a NURBS is refused.
/// @throws data_error  for a NURBS (`what` names the command).
[[nodiscard]] inline bspline<double> polynomial_bspline(const curve& c, const std::string& what) {
  if (const auto* b = std::get_if<bspline<double>>(&c)) return *b;
  if (const auto* z = std::get_if<bezier<double>>(&c)) return to_bspline(*z);
  if (const auto* p = std::get_if<ppoly<double>>(&c)) return to_bspline(*p);
  throw data_error(what + ": a NURBS curve is not supported here (a polynomial form is needed)");
}

/// The curve as a NURBS (a polynomial form with unit weights).
[[nodiscard]] inline nurbs<double> as_nurbs(const curve& c) {
  if (const auto* n = std::get_if<nurbs<double>>(&c)) return *n;
  const bspline<double> b = polynomial_bspline(c, "");
  return nurbs<double>(b.knots(),
                       std::vector<double>(b.control_points().begin(), b.control_points().end()),
                       std::vector<double>(b.size(), 1.0), b.dim());
}

/// 1e-9 times the largest control-point coordinate (at least 1e-9): the default distance
/// tolerance of join.
[[nodiscard]] inline double default_gap_tolerance(const curve& a, const curve& b) {
  double m = 1;
  for (const curve* c : {&a, &b})
    for (double v : curve_control_points(*c)) m = std::max(m, std::fabs(v));
  return 1e-9 * m;
}

/// Adds --from A0 and --to A1 (degrees).
inline void add_angles(CLI::App* sub, double& from, double& to, bool required) {
  auto* f =
      add_number_option(sub, "--from", from, "start angle in degrees (default 0)")->type_name("A0");
  auto* t = add_number_option(sub, "--to", to,
                              "end angle in degrees (default 360; < A0: clockwise; "
                              "|A1 - A0| <= 360)")
                ->type_name("A1");
  if (required) {
    f->required();
    t->required();
  }
}

}  // namespace splinekit::cli
