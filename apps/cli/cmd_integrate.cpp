// SPDX-License-Identifier: MIT
// splinekit integrate: the definite integral of a spline document over its domain or
// [--from, --to], one value per coordinate (calculus.hpp), exactly with --exact.

#include <memory>
#include <optional>
#include <splinekit/calculus.hpp>
#include <utility>

#include "calculus_common.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct integrate_options {
  std::string spline;
  std::string from, to;  // as written: read as double, or exactly with --exact
  std::optional<double> tolerance;
  std::string boundary = "error";
  bool exact = false;
  output_format format = output_format::text;
  std::string output;
};

template <class Real>
std::string format_integral(const std::vector<Real>& v, std::optional<double> error,
                            output_format f) {
  if (f == output_format::json) {
    json_t j;
    j["integral"] = json_numbers(v);
    if (error) j["error"] = json_number(*error);
    return dump_json(j);
  }
  return number_list(v, f == output_format::csv ? "," : " ") + "\n";
}

void run(const integrate_options& o) {
  if (o.tolerance && !(*o.tolerance > 0))
    throw usage_error(fmt::format("--tolerance {} must be > 0", format_number(*o.tolerance)));
  const input in = read_input(o.spline);
  const document doc = read_document(in);
  auto given = [](const std::string& t, const char* opt) -> std::optional<double> {
    if (t.empty()) return std::nullopt;
    return parse_option_number<double>(t, opt);
  };
  const bool periodic = o.boundary == "periodic";
  const boundary bd = periodic ? boundary::periodic : boundary::error;
  if (periodic && std::holds_alternative<nurbs<double>>(doc.shape))
    throw usage_error("integrate: --boundary periodic is for polynomial forms, not NURBS");
  const auto range =
      calculus_range(doc, in.name, given(o.from, "--from"), given(o.to, "--to"), periodic);
  // not a structured binding: the lambdas below capture a and b (Clang 14 cannot)
  const double a = range.first, b = range.second;
  if (o.exact) {
    const exact_curve c = read_exact_curve(in, doc, "integrate");
    const auto v = std::visit(
        [&](const auto& s) {
          const auto d = s.domain();
          const rational ea =
              o.from.empty() ? d.lo : parse_option_number<rational>(o.from, "--from");
          const rational eb = o.to.empty() ? d.hi : parse_option_number<rational>(o.to, "--to");
          return integral(s, ea, eb, bd);
        },
        c);
    write_output(o.output, format_integral(v, std::nullopt, o.format));
    return;
  }
  std::optional<double> error;
  const auto v = std::visit(
      [&](const auto& s) -> std::vector<double> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, nurbs<double>>) {
          const auto r = integral_estimate(s, a, b, o.tolerance.value_or(-1.0));
          error = r.error;
          return r.value;
        } else {
          return integral(s, a, b, bd);
        }
      },
      doc.shape);
  write_output(o.output, format_integral(v, error, o.format));
}

}  // namespace

void register_integrate_command(CLI::App& app) {
  auto o = std::make_shared<integrate_options>();
  auto* sub = app.add_subcommand(
      "integrate", "definite integral of a spline document (one value per coordinate)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--from", o->from, "lower limit (default: start of the domain)")->type_name("A");
  sub->add_option("--to", o->to,
                  "upper limit (default: end of the domain; below --from gives the negative)")
      ->type_name("B");
  sub->add_flag("--exact", o->exact,
                "exact arithmetic: the document's numbers as exact decimals or fractions, the "
                "result exact (not for NURBS)");
  add_number_option(sub, "--tolerance", o->tolerance,
                    "NURBS only: absolute tolerance of the quadrature (default ~2e-13 of the "
                    "integral's scale)")
      ->type_name("T");
  add_calculus_boundary_option(sub, o->boundary);
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
