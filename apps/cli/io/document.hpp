// SPDX-License-Identifier: MIT
#pragma once
// The JSON spline document (docs/format.md): one JSON object per curve, with a version field,
// for each of the library's forms — B-spline, NURBS, Bézier (single or piecewise, optionally
// rational) and piecewise polynomial. Reading validates every field and names the bad one.

#include <splinekit/bezier.hpp>
#include <splinekit/bezier_piece.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <variant>

#include "input.hpp"
#include "numbers.hpp"

namespace splinekit::cli {

/// The document format version this tool writes and reads.
inline constexpr int document_version = 1;

/// Any curve a document can hold, in the library's forms.
using curve = std::variant<bspline<double>, nurbs<double>, bezier<double>, ppoly<double>>;

/// A curve and the optional free-form "meta" object (how it was made), kept as given.
struct document {
  curve shape;
  json_t meta;  ///< null when absent
};

/// Parses and validates a spline document.
/// @throws data_error  "NAME: invalid JSON: parse error at line L, column C: ...", or
///         "NAME: field 'knots[3]': expected a number, got string", or the library's
///         message for a curve that breaks a rule ("NAME: knots must be non-decreasing, ...").
[[nodiscard]] document read_document(const input& in);

/// The document of a curve (with "version" first).
[[nodiscard]] json_t document_json(const curve& c, const json_t& meta = nullptr);

/// A Bézier document: a single curve ("control_points") when there is one segment on [0, 1],
/// else "segments".
[[nodiscard]] json_t bezier_segments_json(const std::vector<bezier_piece<double>>& segments,
                                          std::size_t dim);

/// Layout used for every JSON output: objects one key per line (`"key":value`, no blank, so a
/// line is compact JSON as nlohmann and jq -c print it), arrays of arrays one item per
/// line, everything else compact. Ends with a newline.
[[nodiscard]] std::string dump_json(const json_t& j);

/// A short name of the curve's form: "bspline", "nurbs", "bezier", "ppoly".
[[nodiscard]] std::string form_name(const curve& c);

}  // namespace splinekit::cli
