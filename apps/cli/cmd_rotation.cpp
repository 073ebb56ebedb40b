// SPDX-License-Identifier: MIT
// splinekit rotation: a rotation document (slerp, squad, Catmull-Rom, Kochanek-Bartels) from
// keys t, w, x, y, z (CSV or JSON rows; Kochanek-Bartels may add tension, continuity, bias
// columns), and the output of `eval` for such documents.

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "io/points.hpp"
#include "io/rotation_document.hpp"
#include "rotation_output.hpp"

namespace splinekit::cli {

namespace {

struct rotation_options {
  std::string keys;
  std::string method = "catmull-rom";
  std::string tension, continuity, bias;
  std::string output;
};

void run(const rotation_options& o) {
  const rotation_method method = [&] {
    try {
      return parse_rotation_method(o.method);
    } catch (const invalid_input& e) {
      throw usage_error(fmt::format("--method: {}", e.what()));
    }
  }();
  if (method == rotation_method::step || method == rotation_method::gltf_cubic)
    throw usage_error(
        fmt::format("--method {} is made by 'splinekit gltf import', not from keys", o.method));
  const bool kb = method == rotation_method::kochanek_bartels;
  if (!kb && (!o.tension.empty() || !o.continuity.empty() || !o.bias.empty()))
    throw usage_error("--tension, --continuity and --bias need --method kochanek-bartels");
  const input in = read_input(o.keys);
  const auto table = read_points(in);
  if (table.dim != 5 && !(kb && table.dim == 8))
    throw data_error(fmt::format("{}: rows must be t, w, x, y, z{} but have {} values", in.name,
                                 kb ? " (and optionally tension, continuity, bias)" : "",
                                 table.dim));
  rotation_document d;
  d.method = method;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::size_t line = table.lines.empty() ? i + 1 : table.lines[i];
    const double t = table.at(i, 0);
    if (i > 0 && !(t > d.times.back()))
      throw data_error(
          fmt::format("{}: line {}: t = {} is not greater than the previous key's "
                      "t = {} (key times must increase)",
                      in.name, line, format_number(t), format_number(d.times.back())));
    const double w = table.at(i, 1), x = table.at(i, 2), y = table.at(i, 3), z = table.at(i, 4);
    if (!(std::hypot(std::hypot(w, x), std::hypot(y, z)) > 0))
      throw data_error(fmt::format(
          "{}: line {}: quaternion ({}, {}, {}, {}) has zero norm and is "
          "no rotation",
          in.name, line, format_number(w), format_number(x), format_number(y), format_number(z)));
    d.times.push_back(t);
    d.quaternions.insert(d.quaternions.end(), {w, x, y, z});
    if (table.dim == 8) {
      d.tension.push_back(table.at(i, 5));
      d.continuity.push_back(table.at(i, 6));
      d.bias.push_back(table.at(i, 7));
    }
  }
  if (table.dim == 8 && (!o.tension.empty() || !o.continuity.empty() || !o.bias.empty()))
    throw usage_error("give tension, continuity and bias either as columns or as options");
  if (!o.tension.empty()) d.tension = parse_option_list<double>(o.tension, "--tension");
  if (!o.continuity.empty()) d.continuity = parse_option_list<double>(o.continuity, "--continuity");
  if (!o.bias.empty()) d.bias = parse_option_list<double>(o.bias, "--bias");
  if (kb) {
    // one value for every key or one per key, as written
    const auto r = d.spline();
    d.tension.assign(r.tension().begin(), r.tension().end());
    d.continuity.assign(r.continuity().begin(), r.continuity().end());
    d.bias.assign(r.bias().begin(), r.bias().end());
  } else {
    (void)d.spline();
  }
  write_output(o.output, dump_json(rotation_document_json(d)));
}

}  // namespace

std::string rotation_eval_output(const rotation_spline<double>& r, const std::vector<double>& ts,
                                 int k, boundary b, output_format f) {
  if (k < 0 || k > 2)
    throw usage_error(fmt::format(
        "--derivative {} for a rotation document: 0 (quaternions), 1 (angular velocity) or 2 "
        "(angular acceleration)",
        k));
  std::vector<std::vector<double>> rows;
  for (const double t : ts) {
    if (k == 0) {
      const auto q = r(t, b);
      rows.push_back({q.w, q.x, q.y, q.z});
    } else {
      const auto v = k == 1 ? r.angular_velocity(t, rotation_frame::world, b)
                            : r.angular_acceleration(t, rotation_frame::world, b);
      rows.push_back({v[0], v[1], v[2]});
    }
  }
  static const char* keys[] = {"quaternions", "angular_velocity", "angular_acceleration"};
  if (f == output_format::json) {
    json_t j;
    j["t"] = json_numbers(ts);
    json_t a = json_t::array();
    for (const auto& row : rows) a.push_back(json_numbers(row));
    j[keys[k]] = std::move(a);
    return dump_json(j);
  }
  std::vector<std::vector<std::string>> cells;
  if (f == output_format::text) {
    if (k == 0)
      cells.push_back({"t", "w", "x", "y", "z"});
    else {
      const std::string p = k == 1 ? "omega_" : "alpha_";
      cells.push_back({"t", p + "x", p + "y", p + "z"});
    }
  }
  std::string csv;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> row;
    if (f == output_format::text) row.push_back(format_number(ts[i]));
    for (const double x : rows[i]) row.push_back(format_number(x));
    if (f == output_format::csv)
      csv += join(row, ",") + "\n";
    else
      cells.push_back(std::move(row));
  }
  return f == output_format::csv ? csv : aligned_table(cells);
}

void register_rotation_command(CLI::App& app) {
  auto o = std::make_shared<rotation_options>();
  auto* sub = app.add_subcommand(
      "rotation", "a rotation spline document from keys t, w, x, y, z (docs/rotation.md)");
  sub->add_option("keys", o->keys, "keys: CSV or JSON rows t, w, x, y, z (- for stdin)")
      ->required()
      ->type_name("KEYS.csv");
  sub->add_option("--method", o->method, "slerp|squad|catmull-rom|kochanek-bartels")
      ->default_str("catmull-rom");
  sub->add_option("--tension", o->tension, "Kochanek-Bartels: one value or one per key")
      ->type_name("LIST");
  sub->add_option("--continuity", o->continuity, "Kochanek-Bartels: one value or one per key")
      ->type_name("LIST");
  sub->add_option("--bias", o->bias, "Kochanek-Bartels: one value or one per key")
      ->type_name("LIST");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
