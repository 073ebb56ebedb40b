// SPDX-License-Identifier: MIT
#pragma once
// What the calculus commands (integrate, antiderivative, solve, extrema) share: the optional
// --from/--to range checked against the document's domain, and --exact: the document's
// numbers read again as exact rationals (JSON numbers by their shortest decimal text, strings
// such as "1/3" as written) into the library's forms over splinekit::rational.

#include <fmt/format.h>

#include <optional>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "common.hpp"

namespace splinekit::cli {

/// The polynomial forms over exact rationals that --exact reads.
using exact_curve = std::variant<bspline<rational>, bezier<rational>, ppoly<rational>>;

/// [from, to]: the domain's ends where not given; each given end inside the domain (or
/// anywhere with `periodic`: --boundary periodic repeats the spline with the domain's period).
/// @throws data_error  an end outside the domain (named by its option)
[[nodiscard]] inline std::pair<double, double> calculus_range(const document& doc,
                                                              const std::string& name,
                                                              std::optional<double> from,
                                                              std::optional<double> to,
                                                              bool periodic = false) {
  const auto d = curve_domain(doc.shape);
  for (const auto& [opt, v] : {std::pair{"--from", from}, std::pair{"--to", to}})
    if (v && !periodic && (*v < d.lo || *v > d.hi))
      throw data_error(fmt::format("{} {} is outside the domain [{}, {}] of {}", opt,
                                   format_number(*v), format_number(d.lo), format_number(d.hi),
                                   name));
  return {from.value_or(d.lo), to.value_or(d.hi)};
}

/// --boundary error|periodic of integrate and solve: whether [--from, --to] may leave the
/// domain, the spline repeated with its period there (boundary::periodic).
inline void add_calculus_boundary_option(CLI::App* sub, std::string& target) {
  sub->add_option("--boundary", target,
                  "error: --from/--to inside the domain (default); periodic: anywhere, the "
                  "spline repeated with the domain's period")
      ->check(CLI::IsMember({"error", "periodic"}));
}

/// The coordinate a calculus command works on: --component, or 0 for 1-D documents.
[[nodiscard]] inline std::optional<std::size_t> component_of(const document& doc,
                                                             std::optional<int> c,
                                                             const char* command) {
  const std::size_t dim = curve_dim(doc.shape);
  if (!c) {
    if (dim != 1)
      throw usage_error(
          fmt::format("{}: the document is a curve in {} dimensions; give "
                      "--component 0..{}",
                      command, dim, dim - 1));
    return std::nullopt;
  }
  if (*c < 0 || static_cast<std::size_t>(*c) >= dim)
    throw usage_error(
        fmt::format("--component {} is not a coordinate of a curve in {} "
                    "dimensions (0..{})",
                    *c, dim, dim - 1));
  return static_cast<std::size_t>(*c);
}

/// Adds --from A and --to B (a range inside the document's domain; see calculus_range).
inline void add_range_options(CLI::App* sub, std::optional<double>& from,
                              std::optional<double>& to) {
  add_number_option(sub, "--from", from, "start of the range (default: start of the domain)")
      ->type_name("A");
  add_number_option(sub, "--to", to, "end of the range (default: end of the domain)")
      ->type_name("B");
}

namespace detail_exact {

inline rational exact_number(const json_t& v, const std::string& field, const std::string& name) {
  std::string text = v.is_string() ? v.get<std::string>() : v.dump();
  rational x;
  std::string why;
  if (!parse_number(text, x, why))
    throw data_error(fmt::format("{}: field '{}': '{}' {}", name, field, text, why));
  return x;
}

inline std::vector<rational> exact_numbers(const json_t& v, const std::string& field,
                                           const std::string& name) {
  std::vector<rational> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(exact_number(v[i], fmt::format("{}[{}]", field, i), name));
  return out;
}

// Points [[x, y], ...] or [x, ...], flat (the double reader has checked the shape).
inline std::vector<rational> exact_points(const json_t& v, const std::string& field,
                                          const std::string& name) {
  std::vector<rational> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = fmt::format("{}[{}]", field, i);
    if (v[i].is_array()) {
      auto p = exact_numbers(v[i], item, name);
      out.insert(out.end(), p.begin(), p.end());
    } else {
      out.push_back(exact_number(v[i], item, name));
    }
  }
  return out;
}

}  // namespace detail_exact

/// The document at `path` read exactly (after the ordinary reader has validated it: `doc`).
/// @throws usage_error  a NURBS document (a rational function's integral is not rational)
[[nodiscard]] inline exact_curve read_exact_curve(const input& in, const document& doc,
                                                  const std::string& command) {
  using namespace detail_exact;
  if (std::holds_alternative<nurbs<double>>(doc.shape))
    throw usage_error(
        fmt::format("{} --exact: {} is a NURBS (rational) curve, whose integral "
                    "is not a rational number; leave out --exact",
                    command, in.name));
  const json_t j = json_t::parse(in.text);
  const std::size_t dim = curve_dim(doc.shape);
  const std::string& name = in.name;
  try {
    if (std::holds_alternative<bspline<double>>(doc.shape) && j.contains("knots"))
      return bspline<rational>(j["degree"].get<int>(), exact_numbers(j["knots"], "knots", name),
                               exact_points(j["control_points"], "control_points", name), dim);
    if (std::holds_alternative<bezier<double>>(doc.shape))
      return bezier<rational>(exact_points(j["control_points"], "control_points", name), dim);
    if (j.contains("segments")) {  // piecewise Bézier: its pieces as a piecewise polynomial
      std::vector<bezier_piece<rational>> pieces;
      for (std::size_t s = 0; s < j["segments"].size(); ++s) {
        const json_t& seg = j["segments"][s];
        const std::string f = fmt::format("segments[{}]", s);
        const auto iv = exact_numbers(seg["interval"], f + ".interval", name);
        pieces.push_back({{iv[0], iv[1]},
                          dim,
                          exact_points(seg["control_points"], f + ".control_points", name),
                          {}});
      }
      return to_ppoly(pieces);
    }
    const auto x = exact_numbers(j["breakpoints"], "breakpoints", name);
    std::vector<rational> c;
    std::size_t order = 0;
    for (std::size_t k = 0; k < j["coefficients"].size(); ++k) {
      auto seg = exact_points(j["coefficients"][k], fmt::format("coefficients[{}]", k), name);
      order = seg.size() / dim;
      c.insert(c.end(), seg.begin(), seg.end());
    }
    return ppoly<rational>(x, c, order, dim);
  } catch (const data_error&) {
    throw;
  } catch (const std::exception& e) {
    throw data_error(fmt::format("{}: {}", name, e.what()));
  }
}

/// "1, 2" / "1/3": values joined for the text format.
template <class Real>
[[nodiscard]] std::string number_list(const std::vector<Real>& v, const char* sep = " ") {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out += sep;
    append_number(out, v[i]);
  }
  return out;
}

/// The options solve and extrema share: the document, the range, --component, --format, -o.
struct parameter_command_options {
  std::string spline;
  std::optional<double> from, to;
  std::optional<int> component;
  output_format format = output_format::text;
  std::string output;
};

/// Adds the subcommand `name` with the document, --from/--to, --component (`component_help`),
/// --format and -o.
inline CLI::App* add_parameter_command(CLI::App& app, const std::string& name,
                                       const std::string& description, parameter_command_options& o,
                                       const std::string& component_help) {
  auto* sub = app.add_subcommand(name, description);
  sub->add_option("spline", o.spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_range_options(sub, o.from, o.to);
  sub->add_option("--component", o.component, component_help)->type_name("J");
  add_format_option(sub, o.format);
  add_output_option(sub, o.output);
  return sub;
}

/// Writes the result of solve or extrema in the chosen --format: the JSON object, the csv
/// table ("kind,..." rows) or the text lines (stdout or -o).
inline void write_parameter_result(const parameter_command_options& o, const json_t& json,
                                   const std::string& csv, const std::string& text) {
  write_output(o.output, o.format == output_format::json  ? dump_json(json)
                         : o.format == output_format::csv ? csv
                                                          : text);
}

/// What solve and extrema read: the document, the range [a, b] and the coordinate.
struct parameter_command_input {
  document doc;
  double a, b;
  std::optional<std::size_t> component;
};
[[nodiscard]] inline parameter_command_input read_parameter_input(
    const parameter_command_options& o, const char* command, bool periodic = false) {
  document doc = load_document(o.spline);
  const auto range =
      calculus_range(doc, o.spline == "-" ? "<stdin>" : o.spline, o.from, o.to, periodic);
  const auto c = component_of(doc, o.component, command);
  return {std::move(doc), range.first, range.second, c};
}

}  // namespace splinekit::cli
