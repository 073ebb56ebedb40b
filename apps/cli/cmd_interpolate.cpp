// SPDX-License-Identifier: MIT
// splinekit interpolate: a spline through data points, by any of the library's interpolating
// families, printed as a spline document.

#include <fmt/format.h>

#include <memory>
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/periodic.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <string_view>

#include "commands.hpp"
#include "common.hpp"
#include "data_input.hpp"
#include "io/points.hpp"

namespace splinekit::cli {

namespace {

struct interpolate_options {
  std::string method;
  std::string data;
  bool function = false, closed = false;
  std::vector<std::string> bc_start, bc_end;
  std::string tension, continuity, bias, alpha, tangents, knots;
  int degree = 3;
  std::string parameterization;
  std::string ends = "reflect";
  bool degree_given = false, ends_given = false;
  std::string output;
};

struct condition {
  std::string kind;  // natural, not-a-knot, periodic, clamped, d1, d2, ...
  int order = 0;
  std::vector<double> value;
};

condition parse_condition(const std::string& text, const char* option, std::size_t dim) {
  condition c;
  const auto eq = text.find('=');
  c.kind = text.substr(0, eq);
  if (eq == std::string::npos) {
    if (c.kind != "natural" && c.kind != "not-a-knot" && c.kind != "periodic" &&
        c.kind != "clamped")
      throw usage_error(
          fmt::format("{} '{}': expected natural, not-a-knot, periodic, clamped, "
                      "d1=V or d2=V",
                      option, text));
    return c;
  }
  if (c.kind.size() < 2 || c.kind[0] != 'd' ||
      c.kind.find_first_not_of("0123456789", 1) != std::string::npos)
    throw usage_error(fmt::format("{} '{}': expected dK=V (K the derivative order)", option, text));
  c.order = std::stoi(c.kind.substr(1));
  if (c.order < 1 || c.order > 20)
    throw usage_error(fmt::format("{} '{}': the derivative order must be 1..20", option, text));
  c.value = parse_option_list<double>(text.substr(eq + 1), option);
  if (c.value.size() == 1 && dim > 1) c.value.assign(dim, c.value[0]);
  if (c.value.size() != dim)
    throw usage_error(fmt::format("{} '{}': {} values given, the data has {} coordinate(s)", option,
                                  text, c.value.size(), dim));
  return c;
}

cubic_end<double> cubic_condition(const std::vector<std::string>& list, const char* option,
                                  std::size_t dim, bool closed) {
  if (list.size() > 1)
    throw usage_error(
        fmt::format("{} is given {} times; a cubic spline takes one condition per "
                    "end",
                    option, list.size()));
  if (list.empty()) return closed ? cubic_end<double>::periodic() : cubic_end<double>::not_a_knot();
  const auto c = parse_condition(list[0], option, dim);
  if (c.kind == "natural") return cubic_end<double>::natural();
  if (c.kind == "not-a-knot") return cubic_end<double>::not_a_knot();
  if (c.kind == "periodic") return cubic_end<double>::periodic();
  if (c.kind == "clamped") return cubic_end<double>::first_derivative();
  if (c.order == 1) return cubic_end<double>::first_derivative(c.value);
  if (c.order == 2) return cubic_end<double>::second_derivative(c.value);
  throw usage_error(fmt::format("{} '{}': a cubic spline takes d1=V or d2=V", option, list[0]));
}

std::vector<end_derivative<double>> bspline_conditions(const std::vector<std::string>& list,
                                                       const char* option, std::size_t dim) {
  std::vector<end_derivative<double>> out;
  for (const auto& s : list) {
    const auto c = parse_condition(s, option, dim);
    if (c.kind == "clamped")
      out.push_back({1, std::vector<double>(dim, 0.0)});
    else if (c.order >= 1)
      out.push_back({c.order, c.value});
    else
      throw usage_error(fmt::format("{} '{}': --method bspline takes dK=V or clamped", option, s));
  }
  return out;
}

// --parameterization's value (validated by the option) as the library's enum.
parameterization parameterization_of(const std::string& k) {
  return k == "uniform"
             ? parameterization::uniform
             : (k == "chord" ? parameterization::chord_length : parameterization::centripetal);
}

void run(const interpolate_options& o) {
  const auto& m = o.method;
  const auto reject = [&](bool given, const char* name, const char* methods) {
    if (given)
      throw usage_error(
          fmt::format("{} does not apply to --method {} (only to {})", name, m, methods));
  };
  const bool is_cubic = m == "cubic", is_bspline = m == "bspline",
             is_uniform = m == "uniform-cubic";
  reject((!o.bc_start.empty() || !o.bc_end.empty()) && !is_cubic && !is_bspline && !is_uniform,
         "--bc-start/--bc-end", "cubic, uniform-cubic, bspline");
  reject(!o.tension.empty() && m != "cardinal" && m != "kochanek-bartels", "--tension",
         "cardinal, kochanek-bartels");
  reject((!o.continuity.empty() || !o.bias.empty()) && m != "kochanek-bartels",
         "--continuity/--bias", "kochanek-bartels");
  reject(!o.alpha.empty() && m != "catmull-rom", "--alpha", "catmull-rom");
  reject(!o.tangents.empty() && m != "hermite", "--tangents", "hermite");
  reject(!o.knots.empty() && !is_bspline, "--knots", "bspline");
  reject(o.degree_given && !is_bspline, "--degree", "bspline");
  reject(o.ends_given && m != "cardinal" && m != "catmull-rom" && m != "kochanek-bartels", "--ends",
         "cardinal, catmull-rom, kochanek-bartels");
  reject(!o.parameterization.empty() && !is_bspline && !is_cubic, "--parameterization",
         "bspline, cubic");
  const bool monotone = m == "pchip" || m == "akima" || m == "makima";
  if (monotone && !o.function)
    throw usage_error(fmt::format("--method {} interpolates a function y(x): add --function", m));
  if (monotone && o.closed) throw usage_error(fmt::format("--method {} has no --closed form", m));
  if (is_bspline && o.closed && (!o.bc_start.empty() || !o.bc_end.empty() || !o.knots.empty()))
    throw usage_error(
        "--closed makes a periodic B-spline (knots as SciPy's bc_type='periodic'); it conflicts "
        "with --bc-start/--bc-end and --knots");
  if (o.function && m == "catmull-rom" && !o.alpha.empty())
    throw usage_error("--alpha sets curve parameters; with --function the parameters are x");
  if ((is_cubic || is_uniform) && o.closed && (!o.bc_start.empty() || !o.bc_end.empty()))
    throw usage_error(
        "--closed makes a cubic spline periodic; it conflicts with --bc-start/--bc-end");
  if (o.function && !o.parameterization.empty())
    throw usage_error(
        "--parameterization sets curve parameters; with --function the parameters are x");
  if (m == "hermite" && o.tangents.empty())
    throw usage_error("--method hermite needs --tangents \"tx,ty;...\" (one per point)");

  const input in = read_input(o.data);
  const auto table = read_points(in);
  json_t meta;
  meta["method"] = m;
  if (o.function) meta["function"] = true;
  if (o.closed) meta["closed"] = true;
  std::vector<double> pts;   // values (function: y) flat
  std::vector<double> keys;  // function: x
  std::size_t dim = table.dim;
  if (o.function) {
    auto f = split_function(table, in.name);
    pts = std::move(f.y);
    keys = std::move(f.x);
    dim = f.dim;
  } else {
    pts = table.values;
  }
  const std::span<const double> p(pts);
  const auto number = [](const std::string& s, const char* name) {
    return s.empty() ? 0.0 : parse_option_number<double>(s, name);
  };
  point_spline_options<double> ps;
  ps.closed = o.closed;
  ps.ends = o.ends == "duplicate" ? end_rule::duplicate : end_rule::reflect;
  if (o.function) ps.keys = keys;
  if (o.function && o.closed && !is_bspline) {
    // A closed function: the last x is where the curve returns to the first point.
    throw usage_error(
        "--closed applies to curves, not to --function data (except --method bspline: "
        "periodic data)");
  }
  curve result = ppoly<double>({0.0, 1.0}, {0.0}, 1, 1);
  if (is_cubic) {
    const auto left = cubic_condition(o.bc_start, "--bc-start", dim, o.closed);
    const auto right = cubic_condition(o.bc_end, "--bc-end", dim, o.closed);
    if (o.function) {
      result = cubic_spline<double>(std::span<const double>(keys), p, dim, left, right);
    } else {
      std::vector<double> q = pts;
      if (o.closed) q.insert(q.end(), pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(dim));
      const std::string k = o.parameterization.empty() ? "uniform" : o.parameterization;
      meta["parameterization"] = k;
      const auto kind = parameterization_of(k);
      result = cubic_spline_curve<double>(std::span<const double>(q), dim, kind, left, right);
    }
    if (!o.bc_start.empty()) meta["bc_start"] = o.bc_start[0];
    if (!o.bc_end.empty()) meta["bc_end"] = o.bc_end[0];
  } else if (is_uniform) {
    // the same C2 spline as cubic on equally spaced x (curves: the uniform parameters
    // i / (n - 1) of curve_parameters), built in the uniform B-spline form and printed as that
    // B-spline
    const auto left = cubic_condition(o.bc_start, "--bc-start", dim, o.closed);
    const auto right = cubic_condition(o.bc_end, "--bc-end", dim, o.closed);
    if (o.function) {
      result = to_bspline(
          uniform_cubic_spline<double>(std::span<const double>(keys), p, dim, left, right));
    } else {
      std::vector<double> q = pts;
      if (o.closed) q.insert(q.end(), pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(dim));
      const std::vector<double> t =
          curve_parameters(std::span<const double>(q), dim, parameterization::uniform);
      result = to_bspline(uniform_cubic_spline<double>(
          std::span<const double>(t), std::span<const double>(q), dim, left, right));
    }
    if (!o.bc_start.empty()) meta["bc_start"] = o.bc_start[0];
    if (!o.bc_end.empty()) meta["bc_end"] = o.bc_end[0];
  } else if (m == "hermite") {
    const auto tg = parse_inline_points<double>(o.tangents, "--tangents");
    if (tg.dim != dim || tg.size() != pts.size() / dim)
      throw usage_error(
          fmt::format("--tangents: {} tangents of {} coordinates given, but the "
                      "data has {} points of {}",
                      tg.size(), tg.dim, pts.size() / dim, dim));
    hermite_options<double> ho{o.function ? keys : std::vector<double>{}, o.closed};
    result = to_ppoly(hermite_spline<double>(p, std::span<const double>(tg.values), dim, ho));
  } else if (m == "cardinal") {
    const double t = number(o.tension, "--tension");
    meta["tension"] = json_number(t);
    result = to_ppoly(cardinal<double>(p, dim, t, ps));
  } else if (m == "catmull-rom") {
    if (o.function) {
      result = to_ppoly(cardinal<double>(p, dim, 0.0, ps));
    } else {
      catmull_rom_options<double> co;
      co.alpha = number(o.alpha, "--alpha");
      co.closed = o.closed;
      co.ends = ps.ends;
      meta["alpha"] = json_number(co.alpha);
      result = to_ppoly(catmull_rom<double>(p, dim, co));
    }
  } else if (m == "kochanek-bartels") {
    const double t = number(o.tension, "--tension"), c = number(o.continuity, "--continuity"),
                 b = number(o.bias, "--bias");
    meta["tension"] = json_number(t);
    meta["continuity"] = json_number(c);
    meta["bias"] = json_number(b);
    result = to_ppoly(kochanek_bartels<double>(p, dim, t, c, b, ps));
  } else if (monotone) {
    const std::span<const double> x(keys);
    result = m == "pchip"   ? pchip<double>(x, p, dim)
             : m == "akima" ? akima<double>(x, p, dim)
                            : makima<double>(x, p, dim);
  } else {  // bspline
    interpolation_options<double> io;
    io.degree = o.degree;
    io.start = bspline_conditions(o.bc_start, "--bc-start", dim);
    io.end = bspline_conditions(o.bc_end, "--bc-end", dim);
    meta["degree"] = o.degree;
    if (!o.bc_start.empty()) meta["bc_start"] = o.bc_start;
    if (!o.bc_end.empty()) meta["bc_end"] = o.bc_end;
    if (!o.knots.empty()) {
      io.placement = knot_placement::given;
      io.knots = parse_option_list<double>(o.knots, "--knots");
    } else {
      // Curves: knots averaged from the parameters (The NURBS Book eq. 9.8); functions: SciPy's
      // make_interp_spline choice (not-a-knot for odd degrees).
      io.placement = o.function ? knot_placement::scipy : knot_placement::averaging;
    }
    const std::string k = o.parameterization.empty() ? "chord" : o.parameterization;
    try {
      if (o.closed) {  // periodic: C^{degree-1} across the seam (docs/periodic.md)
        meta["periodic"] = true;
        if (o.function) {
          result = interpolate_periodic<double>(std::span<const double>(keys), p, dim, o.degree);
        } else {
          meta["parameterization"] = k;
          const auto kind = parameterization_of(k);
          result = interpolate_closed_curve<double>(p, dim, kind, o.degree);
        }
      } else if (o.function) {
        result = interpolate<double>(std::span<const double>(keys), p, dim, io);
      } else {
        meta["parameterization"] = k;
        const auto kind = parameterization_of(k);
        result = interpolate_curve<double>(p, dim, kind, io);
      }
    } catch (const invalid_input& e) {
      // the library names the knots' count or domain; say which option gave them (errors
      // about the data or the conditions pass unchanged)
      if (o.knots.empty() || std::string_view(e.what()).find("knot") == std::string_view::npos)
        throw;
      throw invalid_input(fmt::format("--knots: {}", e.what()));
    }
  }
  write_output(o.output, dump_json(document_json(result, meta)));
}

}  // namespace

void register_interpolate_command(CLI::App& app) {
  auto o = std::make_shared<interpolate_options>();
  auto* sub = app.add_subcommand("interpolate", "a spline through data points, as a document");
  sub->add_option("--method,-m", o->method,
                  "cubic|uniform-cubic|hermite|cardinal|catmull-rom|kochanek-bartels|pchip|akima|"
                  "makima|bspline")
      ->required()
      ->check(CLI::IsMember({"cubic", "uniform-cubic", "hermite", "cardinal", "catmull-rom",
                             "kochanek-bartels", "pchip", "akima", "makima", "bspline"}));
  sub->add_option("data", o->data, "points: CSV or JSON file (default stdin)")->type_name("DATA");
  sub->add_flag("--function", o->function,
                "first column is x (strictly increasing), the others y(x)");
  sub->add_flag("--closed", o->closed,
                "a closed loop (cubic, uniform-cubic, bspline: periodic; point families)");
  sub->add_option("--bc-start", o->bc_start,
                  "start condition: natural|not-a-knot|periodic|clamped|d1=V|d2=V (repeatable "
                  "for bspline)")
      ->type_name("BC")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--bc-end", o->bc_end, "end condition, as --bc-start")
      ->type_name("BC")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option("--tension,-t", o->tension, "tension (cardinal, kochanek-bartels)");
  sub->add_option("--continuity,-c", o->continuity, "continuity (kochanek-bartels)");
  sub->add_option("--bias,-b", o->bias, "bias (kochanek-bartels)");
  sub->add_option("--alpha", o->alpha, "Catmull-Rom: 0 uniform, 0.5 centripetal, 1 chordal");
  sub->add_option("--tangents", o->tangents, "hermite: one tangent per point, \"tx,ty;...\"");
  sub->add_option("--degree,-p", o->degree, "bspline: degree (default 3)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--knots", o->knots, "bspline: the full knot vector (ends repeated)")
      ->type_name("LIST");
  sub->add_option("--parameterization", o->parameterization,
                  "curve parameters: uniform|chord|centripetal (bspline default chord, cubic "
                  "default uniform)")
      ->check(CLI::IsMember({"uniform", "chord", "centripetal"}));
  sub->add_option("--ends", o->ends, "point families' missing neighbour: reflect|duplicate")
      ->check(CLI::IsMember({"reflect", "duplicate"}))
      ->default_str("reflect");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o, sub] {
    o->degree_given = sub->count("--degree") > 0;
    o->ends_given = sub->count("--ends") > 0;
    run(*o);
  });
}

}  // namespace splinekit::cli
