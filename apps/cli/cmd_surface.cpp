// SPDX-License-Identifier: MIT
// splinekit surface: the group of surface subcommands (surface_commands.hpp), and what they
// share.

#include <fmt/format.h>

#include <string_view>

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
}

}  // namespace splinekit::cli
