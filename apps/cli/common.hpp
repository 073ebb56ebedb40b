// SPDX-License-Identifier: MIT
#pragma once
// What every subcommand shares: the --format and -o options, writing a result atomically
// (a temporary file renamed into place, or stdout only once the result is complete), and
// the operations every curve form supports (domain, evaluation, control points).

#include <CLI/CLI.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/document.hpp"
#include "io/errors.hpp"
#include "io/numbers.hpp"

namespace splinekit::cli {

enum class output_format { text, json, csv };

/// Adds `--format` (text|json|csv, or the subset `allowed`) with default `def`.
void add_format_option(CLI::App* sub, output_format& f,
                       std::vector<std::string> allowed = {"text", "json", "csv"},
                       output_format def = output_format::text);

/// Adds `--format json` to a command whose result is a JSON document (interpolate, fit, ...):
/// json is the only format there, so the option changes nothing, but a script that passes
/// --format json to every command works with these too.
void add_document_format_option(CLI::App* sub);

/// Adds a number option read strictly by parse_option_number (finite decimals, exponents and
/// fractions "1/3"; "nan", "inf", "1e999", "0x10" are usage errors naming the option).
CLI::Option* add_number_option(CLI::App* sub, const std::string& names, double& target,
                               const std::string& description);
CLI::Option* add_number_option(CLI::App* sub, const std::string& names,
                               std::optional<double>& target, const std::string& description);

/// Adds `-o,--output FILE` (default: stdout).
void add_output_option(CLI::App* sub, std::string& path);

/// Writes `content` to stdout (path "" or "-") or atomically to `path`.
/// @throws data_error  when the file cannot be written (no partial file is left).
void write_output(const std::string& path, const std::string& content);

/// Several results at once: every file is written to a temporary file first and renamed into
/// place only when all were written; what goes to stdout ("" or "-") is printed last, so a
/// failure leaves neither a partial file nor partial output.
void write_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

/// Text files of a directory, written only after all were produced.
void write_directory(const std::string& dir,
                     const std::vector<std::pair<std::string, std::string>>& files);

// --- curve operations over every form --------------------------------------------------------

[[nodiscard]] interval<double> curve_domain(const curve& c);
[[nodiscard]] std::size_t curve_dim(const curve& c);
[[nodiscard]] int curve_degree(const curve& c);
/// The k-th derivative at u (k = 0: the point).
[[nodiscard]] std::vector<double> curve_eval(const curve& c, double u, int k = 0,
                                             boundary b = boundary::error);
/// The control points (flat) of the B-spline, NURBS or Bézier form; empty for ppoly.
[[nodiscard]] std::vector<double> curve_control_points(const curve& c);
/// Parameters of the knots/breakpoints inside the domain (ends included).
[[nodiscard]] std::vector<double> curve_breakpoints(const curve& c);

/// "(1, 2)" style point text; one coordinate prints bare.
[[nodiscard]] std::string point_text(std::span<const double> p);

/// Rows of cells as text, each column right-aligned to its widest cell, two blanks apart.
[[nodiscard]] std::string aligned_table(const std::vector<std::vector<std::string>>& cells);

/// Joins strings.
[[nodiscard]] std::string join(const std::vector<std::string>& v, const std::string& sep);

/// Reads the document named `path` ("-" for stdin).
[[nodiscard]] document load_document(const std::string& path);

}  // namespace splinekit::cli

namespace splinekit::cli {
/// Adds `--boundary error|clamp|extrapolate|periodic` (what evaluation does outside the domain).
void add_boundary_option(CLI::App* sub, boundary& b);
}  // namespace splinekit::cli

namespace splinekit::cli {
/// Default absolute arc-length tolerance: 1e-10 times the size of the curve's bounding box
/// (of its control points, or of sampled points for ppoly), at least 1e-300.
[[nodiscard]] double curve_length_tolerance(const curve& c);

/// The curve in the B-spline form (bspline or nurbs): Bézier curves convert exactly.
/// @throws data_error  for a ppoly (`what` names the command).
[[nodiscard]] std::variant<bspline<double>, nurbs<double>> bspline_form(const curve& c,
                                                                        const std::string& what);
}  // namespace splinekit::cli
