// SPDX-License-Identifier: MIT
// splinekit basis: one B-spline basis function B_{i,p} as exact polynomial pieces, or the
// values (or derivatives) of all basis functions at given parameters; optionally a plot.

#include <fmt/format.h>

#include <memory>
#include <splinekit/basis.hpp>
#include <splinekit/rational.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "formula.hpp"
#include "plot.hpp"

namespace splinekit::cli {

namespace {

struct basis_options {
  std::string knots;
  int degree = -1;
  int order = -1;
  int index = -1;
  std::string at;
  int derivative = 0;
  bool exact = false;
  output_format format = output_format::text;
  std::string output;
  std::string plot;
};

/// c0 + c1 u + ... differentiated k times.
template <class Real>
std::vector<Real> differentiate(std::vector<Real> c, int k) {
  for (int r = 0; r < k; ++r) {
    if (c.size() <= 1) return {Real(0)};
    std::vector<Real> d(c.size() - 1);
    for (std::size_t j = 1; j < c.size(); ++j) d[j - 1] = c[j] * Real(static_cast<int>(j));
    c = std::move(d);
  }
  while (c.size() > 1 && c.back() == Real(0)) c.pop_back();
  return c;
}

template <class Real>
std::string number_list(const std::vector<Real>& v) {
  std::vector<std::string> s;
  for (const auto& x : v) s.push_back(format_number(x));
  return "[" + join(s, ", ") + "]";
}

template <class Real>
std::string run_typed(const basis_options& o, int p) {
  const auto knots = parse_option_list<Real>(o.knots, "--knots");
  if (p < 0) throw usage_error(fmt::format("--degree {} must be >= 0", p));
  if (knots.size() < static_cast<std::size_t>(p) + 2)
    throw data_error(
        fmt::format("--knots: degree {} needs at least {} knots, got {}", p, p + 2, knots.size()));
  const std::size_t count = knots.size() - static_cast<std::size_t>(p) - 1;
  const std::string name_d =
      o.derivative > 0 ? fmt::format("d^{}/du^{} ", o.derivative, o.derivative) : "";
  if (o.index >= 0) {
    const auto i = static_cast<std::size_t>(o.index);
    if (i >= count)
      throw data_error(
          fmt::format("--index {} is out of range: {} knots of degree {} give "
                      "functions 0..{}",
                      o.index, knots.size(), p, count - 1));
    auto pieces = basis_polynomial(std::span<const Real>(knots), p, i);
    for (auto& piece : pieces) piece.coefficients = differentiate(piece.coefficients, o.derivative);
    const bool zero = pieces.empty();
    std::string reason;
    if (zero) {
      const Real& a = knots[i];
      std::size_t mult = 0;
      for (const auto& x : knots) mult += x == a ? 1 : 0;
      reason = fmt::format(
          "B_{} of degree {} (order {}) is identically zero: its support [t_{}, t_{}] = [{}, {}] "
          "is a single point, because knot {} has multiplicity {}, above the order {}",
          i, p, p + 1, i, i + static_cast<std::size_t>(p) + 1, format_number(a), format_number(a),
          format_number(a), mult, p + 1);
    }
    std::string out;
    if (o.format == output_format::json) {
      json_t j;
      j["index"] = o.index;
      j["degree"] = p;
      j["order"] = p + 1;
      if (o.derivative > 0) j["derivative"] = o.derivative;
      j["knots"] = json_numbers(knots);
      json_t ps = json_t::array();
      for (const auto& piece : pieces) {
        json_t pj;
        pj["interval"] = json_numbers(std::vector<Real>{piece.lo, piece.hi});
        pj["coefficients"] = json_numbers(piece.coefficients);
        ps.push_back(std::move(pj));
      }
      j["pieces"] = std::move(ps);
      j["identically_zero"] = zero;
      if (zero) j["reason"] = reason;
      out = dump_json(j);
    } else if (o.format == output_format::csv) {
      for (const auto& piece : pieces) {
        std::vector<std::string> row{format_number(piece.lo), format_number(piece.hi)};
        for (const auto& c : piece.coefficients) row.push_back(format_number(c));
        out += join(row, ",") + "\n";
      }
    } else {
      out = fmt::format(
          "{}B_{{{},{}}} (degree {}, order {}; the scope text writes B_{{i,d}} with "
          "d the order) on knots {}:\n",
          name_d, i, p + 1, p, p + 1, number_list(knots));
      if (zero) {
        out += "  0 for all u: " + reason + "\n";
      } else {
        std::vector<std::string> f;
        std::size_t width = 0;
        for (const auto& piece : pieces) {
          f.push_back(polynomial_text(piece.coefficients));
          width = std::max(width, f.back().size());
        }
        // Each piece holds the parameters knot_interval() assigns to its interval: [lo, hi)
        // mostly, closed at the domain's right end t_n and at the last knot, and open at its
        // left end when it starts at t_n.
        const std::span<const Real> t(knots);
        for (std::size_t k = 0; k < pieces.size(); ++k) {
          const std::size_t own =
              knot_interval(t, p, (pieces[k].lo + pieces[k].hi) / Real(2));  // inside: its own
          const bool open_lo = knot_interval(t, p, pieces[k].lo) != own;
          const bool closed_hi = knot_interval(t, p, pieces[k].hi) == own;
          out += fmt::format(
              "  {:<{}}  for {} {} u {} {}\n", f[k], width, format_number(pieces[k].lo),
              open_lo ? "<" : "<=", closed_hi ? "<=" : "<", format_number(pieces[k].hi));
        }
        out += fmt::format("  {:<{}}  otherwise\n", "0", width);
      }
    }
    return out;
  }
  if (o.at.empty()) return {};  // only a plot was asked for
  const auto us = parse_option_list<Real>(o.at, "--at");
  std::vector<std::vector<Real>> values;
  for (const auto& u : us)
    values.push_back(basis_values(std::span<const Real>(knots), p, u, o.derivative));
  std::string out;
  if (o.format == output_format::json) {
    json_t j;
    j["degree"] = p;
    if (o.derivative > 0) j["derivative"] = o.derivative;
    j["u"] = json_numbers(us);
    json_t vs = json_t::array();
    for (const auto& row : values) vs.push_back(json_numbers(row));
    j["values"] = std::move(vs);
    out = dump_json(j);
  } else if (o.format == output_format::csv) {
    for (const auto& row : values) {
      std::vector<std::string> s;
      for (const auto& x : row) s.push_back(format_number(x));
      out += join(s, ",") + "\n";
    }
  } else {
    std::vector<std::vector<std::string>> cells;
    std::vector<std::string> head{"u"};
    for (std::size_t i = 0; i < count; ++i) head.push_back(fmt::format("{}B_{}", name_d, i));
    cells.push_back(head);
    for (std::size_t r = 0; r < us.size(); ++r) {
      std::vector<std::string> row{format_number(us[r])};
      for (const auto& x : values[r]) row.push_back(format_number(x));
      cells.push_back(std::move(row));
    }
    out = aligned_table(cells);
  }
  return out;
}

void run(const basis_options& o) {
  if (o.degree < 0 && o.order < 0) throw usage_error("basis: give --degree P or --order D");
  if (o.order == 0) throw usage_error("--order must be >= 1 (order = degree + 1)");
  const int p = o.degree >= 0 ? o.degree : o.order - 1;
  if (o.index < 0 && o.at.empty() && o.plot.empty())
    throw usage_error("basis: give --index I, --at LIST or --plot FILE");
  if (o.derivative < 0) throw usage_error("--derivative must be >= 0");
  // Everything is computed before anything is written.
  const std::string out = o.exact ? run_typed<rational>(o, p) : run_typed<double>(o, p);
  std::vector<std::pair<std::string, std::string>> outputs;
  if (!o.plot.empty()) {
    const auto knots = parse_option_list<double>(o.knots, "--knots");
    // Validates the knots, the degree and the index, as run_typed did for the other outputs.
    (void)basis_polynomial(std::span<const double>(knots), p,
                           o.index >= 0 ? static_cast<std::size_t>(o.index) : 0);
    outputs.emplace_back(o.plot, plot_basis_svg(knots, p, o.index, ""));
  }
  if (o.index >= 0 || !o.at.empty()) outputs.emplace_back(o.output, out);
  write_outputs(outputs);
}

}  // namespace

void register_basis_command(CLI::App& app) {
  auto o = std::make_shared<basis_options>();
  auto* sub = app.add_subcommand(
      "basis", "B-spline basis functions: B_{i,p} as polynomial pieces, or all values at u");
  sub->add_option("--knots", o->knots, "knot vector, comma-separated (any multiplicities)")
      ->required()
      ->type_name("LIST");
  auto* deg = sub->add_option("--degree,-p", o->degree, "degree p")->type_name("P");
  auto* ord = sub->add_option("--order", o->order, "order d = p + 1 (the scope text's B_{i,d})")
                  ->type_name("D");
  deg->excludes(ord);
  auto* idx =
      sub->add_option("--index,-i", o->index, "print B_{I,p} as polynomial pieces")->type_name("I");
  auto* at = sub->add_option("--at", o->at, "print all basis functions at these parameters")
                 ->type_name("LIST");
  idx->excludes(at);
  sub->add_option("--derivative,-k", o->derivative, "the K-th derivative instead of the values")
      ->type_name("K");
  sub->add_flag("--exact", o->exact,
                "exact arithmetic: inputs are exact decimals or fractions (1/3), outputs exact "
                "strings");
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->add_option("--plot", o->plot, "also draw all basis functions (SVG)")->type_name("FILE");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
