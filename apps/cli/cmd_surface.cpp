// SPDX-License-Identifier: MIT
// splinekit surface: the group of surface subcommands (surface_commands.hpp), and what they
// share.

#include <fmt/format.h>

#include <string_view>

#include "cad_common.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

surface_document load_surface_document(const std::string& path) {
  return read_surface_document(read_input(path));
}

std::vector<std::array<double, 2>> parse_parameter_pairs(const std::string& text,
                                                         const std::string& option) {
  std::vector<std::array<double, 2>> out;
  if (!text.empty() && text.front() == '@') {
    const input in = read_input(text.substr(1));
    if (looks_like_json(in.text)) {
      const json_t j = json_t::parse(in.text, nullptr, false);
      if (j.is_discarded() || !j.is_array())
        throw data_error(in.name + ": expected a JSON array of [u, v] pairs");
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_array() || j[i].size() != 2 || !j[i][0].is_number() || !j[i][1].is_number())
          throw data_error(
              fmt::format("{}: item [{}] is not a pair [u, v] of numbers", in.name, i));
        const std::array<double, 2> p{j[i][0].get<double>(), j[i][1].get<double>()};
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
          throw data_error(fmt::format("{}: item [{}] is not finite", in.name, i));
        out.push_back(p);
      }
      return out;
    }
    std::string joined;  // CSV rows "u,v": the same syntax as the option, one pair per line
    std::size_t line = 0;
    for (const auto row : split(in.text, '\n')) {
      ++line;
      std::string_view r = row;
      while (!r.empty() && (r.back() == '\r' || r.back() == ' ')) r.remove_suffix(1);
      if (r.empty() || r.front() == '#') continue;
      const auto v = parse_option_list<double>(r, fmt::format("{} line {}", in.name, line));
      if (v.size() != 2)
        throw data_error(
            fmt::format("{} line {}: expected \"u,v\", got {} values", in.name, line, v.size()));
      out.push_back({v[0], v[1]});
    }
    if (out.empty()) throw data_error(in.name + ": no parameter pairs");
    return out;
  }
  std::size_t i = 0;
  for (const auto item : split(text, ';')) {
    const auto v = parse_option_list<double>(item, fmt::format("{} item {}", option, i));
    if (v.size() != 2)
      throw usage_error(fmt::format("{} item {} '{}': expected \"u,v\"", option, i, item));
    out.push_back({v[0], v[1]});
    ++i;
  }
  return out;
}

std::array<double, 3> parse_vec3(const std::string& text, const std::string& option,
                                 std::array<double, 3> def) {
  if (text.empty()) return def;
  const auto v = parse_option_list<double>(text, option);
  if (v.size() != 3)
    throw usage_error(fmt::format("{} '{}': expected X,Y,Z (3 numbers)", option, text));
  return {v[0], v[1], v[2]};
}

std::array<std::array<double, 3>, 2> parse_point_direction(const std::string& text,
                                                           const std::string& option) {
  const auto parts = split(text, ';');
  if (parts.size() != 2)
    throw usage_error(
        fmt::format("{} '{}': expected \"px,py,pz;dx,dy,dz\" (a point and a "
                    "direction)",
                    option, text));
  return {parse_vec3(std::string(parts[0]), option + " point"),
          parse_vec3(std::string(parts[1]), option + " direction")};
}

nurbs<double> load_nurbs_curve(const std::string& path) {
  return as_nurbs(load_document(path).shape);
}

void write_surface_output(const std::string& output, const surface& s, const std::string& what) {
  json_t meta;
  meta["construction"] = what;
  write_output(output, dump_json(surface_document_json(s, meta)));
}

std::array<interval<double>, 2> surface_domain(const surface& s) {
  return std::visit(
      [](const auto& f) {
        return std::array<interval<double>, 2>{f.domain_u(), f.domain_v()};
      },
      s);
}

CLI::App* add_pairs_command(CLI::App& group, const std::string& name,
                            const std::string& description, pairs_command_options& o) {
  auto* sub = group.add_subcommand(name, description);
  sub->add_option("surface", o.document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  sub->add_option("--at", o.at, "parameter pairs \"u,v;u,v;...\" or @FILE")
      ->required()
      ->type_name("U,V;...|@FILE");
  add_boundary_option(sub, o.policy);
  add_format_option(sub, o.format);
  add_output_option(sub, o.output);
  return sub;
}

pairs_input read_pairs_input(const pairs_command_options& o) {
  auto uv = parse_parameter_pairs(o.at, "--at");
  return {std::move(uv), load_surface_document(o.document)};
}

std::string pairs_output(const std::vector<std::array<double, 2>>& uv,
                         const std::vector<std::vector<double>>& rows, output_format f,
                         const std::string& json_key, const std::string& csv_header) {
  if (f != output_format::json) return pairs_table(uv, rows, f, csv_header);
  json_t a = json_t::array();
  for (const auto& r : rows) a.push_back(json_numbers(r));
  json_t j;
  j[json_key] = std::move(a);
  return dump_json(j);
}

std::string pairs_table(const std::vector<std::array<double, 2>>& uv,
                        const std::vector<std::vector<double>>& rows, output_format f,
                        const std::string& csv_header) {
  std::string out;
  const char* sep = f == output_format::csv ? "," : " ";
  if (f == output_format::csv) out += csv_header + "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out += format_number(uv[i][0]) + sep + format_number(uv[i][1]);
    for (const double x : rows[i]) out += sep + format_number(x);
    out += "\n";
  }
  return out;
}

void add_grid_options(CLI::App* sub, grid_command_options& o,
                      const std::string& parameterization_help) {
  sub->add_option("grid", o.grid,
                  "GRID.json: {\"points\": [[[x, y, z], ...], ...]} (rows along u), or with "
                  "--function {\"x\": [...], \"y\": [...], \"z\": [[...], ...]} (default stdin)")
      ->type_name("GRID.json");
  sub->add_option("--degree,-p", o.degree, "degrees along u and v (default 3,3)")->type_name("P,Q");
  sub->add_flag("--function", o.function, "the input is z[i][j] at (x[i], y[j])");
  sub->add_option("--parameterization", o.parameterization, parameterization_help)
      ->check(CLI::IsMember({"uniform", "chord", "centripetal"}));
  add_document_format_option(sub);
  add_output_option(sub, o.output);
}

parameterization grid_parameterization(const grid_command_options& o, json_t& meta) {
  if (o.function) {
    if (!o.parameterization.empty())
      throw usage_error(
          "--parameterization sets grid parameters; with --function they are x and y");
    return parameterization::uniform;  // unused: x and y are the parameters
  }
  const std::string k = o.parameterization.empty() ? "chord" : o.parameterization;
  meta["parameterization"] = k;
  return k == "uniform" ? parameterization::uniform
         : k == "chord" ? parameterization::chord_length
                        : parameterization::centripetal;
}

void add_direction_option(CLI::App* sub, char& direction) {
  sub->add_option_function<std::string>(
         "--direction,-d",
         [&direction](const std::string& d) {
           if (d != "u" && d != "v")
             throw usage_error(fmt::format("--direction '{}': expected u or v", d));
           direction = d[0];
         },
         "the parameter direction the operation acts along")
      ->required()
      ->type_name("u|v");
}

void register_surface_command(CLI::App& app) {
  auto* sub = app.add_subcommand("surface", "B-spline and NURBS surfaces (docs/surfaces.md)");
  sub->require_subcommand(1);
  register_surface_eval_command(*sub);
  register_surface_interpolate_command(*sub);
  register_surface_fit_command(*sub);
  register_surface_normal_command(*sub);
  register_surface_curvature_command(*sub);
  register_surface_insert_knot_command(*sub);
  register_surface_elevate_command(*sub);
  register_surface_iso_command(*sub);
  register_surface_split_command(*sub);
  register_surface_primitive_command(*sub);
  register_surface_tessellate_command(*sub);
  register_surface_plot_command(*sub);
  register_surface_closest_command(*sub);
  register_surface_intersect_command(*sub);
  register_surface_revolve_command(*sub);
  register_surface_extrude_command(*sub);
  register_surface_loft_command(*sub);
  register_surface_ruled_command(*sub);
}

}  // namespace splinekit::cli
