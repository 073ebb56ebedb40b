// SPDX-License-Identifier: MIT
// splinekit gallery: an index.html with one SVG per family, drawn from the bundled examples
// (examples/data, compiled in), and the scope text's exercises worked out exactly.

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <splinekit/basis.hpp>
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/rational.hpp>
#include <splinekit/segment.hpp>
#include <splinekit/version.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "embedded_examples.hpp"
#include "formula.hpp"
#include "io/points.hpp"
#include "plot.hpp"

namespace splinekit::cli {

namespace {

struct gallery_options {
  std::string output;
  std::string data;
};

class gallery {
 public:
  explicit gallery(std::string data_dir) : data_dir_(std::move(data_dir)) {}

  [[nodiscard]] input example(const std::string& name) const {
    if (!data_dir_.empty()) return read_input((std::filesystem::path(data_dir_) / name).string());
    for (const auto& f : embedded_examples())
      if (f.name == name) return {"examples/data/" + name, f.content};
    throw data_error("the bundled example " + name + " is missing from this build");
  }

  void figure(const std::string& file, const std::string& caption, const std::string& svg) {
    files_.push_back({file, svg});
    figures_ += fmt::format(
        "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption>"
        "</figure>\n",
        file, caption, caption);
  }

  void exercise(const std::string& title, const std::string& command, const std::string& body) {
    exercises_ += fmt::format(
        "<section class=\"ex\"><h3>{}</h3><pre class=\"cmd\">$ {}</pre>"
        "<pre>{}</pre></section>\n",
        title, html(command), html(body));
  }

  [[nodiscard]] std::vector<std::pair<std::string, std::string>> files() const {
    auto all = files_;
    all.push_back({"index.html", page()});
    return all;
  }

  static std::string html(const std::string& s) {
    std::string out;
    for (const char c : s) {
      if (c == '<')
        out += "&lt;";
      else if (c == '>')
        out += "&gt;";
      else if (c == '&')
        out += "&amp;";
      else
        out += c;
    }
    return out;
  }

 private:
  [[nodiscard]] std::string page() const {
    return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
           "<title>splinekit gallery</title><style>"
           "body{font-family:Helvetica,Arial,sans-serif;margin:2em auto;max-width:1500px;"
           "color:#222;padding:0 1em}h1{margin-bottom:0}"
           ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(480px,1fr));"
           "gap:1.2em}figure{margin:0;border:1px solid #ddd;border-radius:6px;padding:.5em;"
           "background:#fff}figure img{width:100%}figcaption{font-size:.9em;color:#444}"
           "pre{background:#f6f8fa;padding:.6em;border-radius:4px;overflow-x:auto}"
           "pre.cmd{background:#222;color:#eee}.ex{margin-bottom:1.5em}</style></head><body>\n"
           "<h1>splinekit gallery</h1><p>Every family of the library, drawn by "
           "<code>splinekit plot</code> from the bundled examples (examples/data), and the "
           "scope text's exercises computed in exact rational arithmetic. Made by "
           "<code>splinekit gallery</code>, version " +
           std::string(version_string) +
           ".</p>\n<p>Every family live under the mouse, computed by the same core compiled to "
           "WebAssembly: the <a href=\"../build/web/index.html\">playground</a> "
           "(<code>bash scripts/web.sh</code> builds it into <code>build/web/</code>; "
           "docs/playground.md).</p>\n<h2>Families</h2><div class=\"grid\">\n" +
           figures_ + "</div>\n<h2>The scope text's exercises, exactly</h2>\n" + exercises_ +
           "</body></html>\n";
  }

  std::string data_dir_;
  std::vector<std::pair<std::string, std::string>> files_;
  std::string figures_, exercises_;
};

std::string vec(const std::vector<rational>& v) {
  std::vector<std::string> s;
  for (const auto& x : v) s.push_back(x.to_string());
  return "(" + join(s, ", ") + ")";
}

std::vector<rational> exact_list(std::initializer_list<int> v) {
  std::vector<rational> out;
  for (const int x : v) out.emplace_back(x);
  return out;
}

std::string basis_pieces_text(const std::vector<rational>& t, int p, std::size_t i) {
  const auto pieces = basis_polynomial(std::span<const rational>(t), p, i);
  if (pieces.empty()) return "0 for every u: the function is identically zero\n";
  std::string s;
  for (const auto& piece : pieces)
    s += fmt::format("  {}   for {} <= u < {}\n", polynomial_text(piece.coefficients),
                     piece.lo.to_string(), piece.hi.to_string());
  return s;
}

void add_exercises(gallery& g) {
  {
    const auto t = exact_list({0, 1, 2, 3, 4});
    const knot_vector<rational> k(t, 1);
    g.exercise("B<sub>0,2</sub> on the knot vector [0, 1, 2, 3, 4]",
               "splinekit basis --knots 0,1,2,3,4 --order 2 --index 0 --exact",
               "B_{0,2}(u) =\n" + basis_pieces_text(t, 1, 0) +
                   fmt::format("A uniform B-spline of degree 1 with {} control points: valid "
                               "u-range [{}, {}]\n",
                               k.count(), k.domain().lo.to_string(), k.domain().hi.to_string()));
  }
  {
    const auto t = exact_list({0, 0, 1, 2, 3});
    g.exercise("B<sub>0,2</sub> on the knot vector [0, 0, 1, 2, 3]",
               "splinekit basis --knots 0,0,1,2,3 --order 2 --index 0 --exact",
               "B_{0,2}(u) =\n" + basis_pieces_text(t, 1, 0));
  }
  {
    const auto t = exact_list({0, 0, 0, 1, 2});
    g.exercise("Tripling knot 0: [0, 0, 0, 1, 2]",
               "splinekit basis --knots 0,0,0,1,2 --order 2 --index 0 --exact",
               "B_{0,2}(u) = " + basis_pieces_text(t, 1, 0) +
                   "Knot 0 has multiplicity 3, above the order 2: no weight for P_0.\n");
  }
  {
    using c = segment_condition<rational>;
    const auto q = segment_from_conditions<rational>(std::vector<c>{
        {0, 0, exact_list({0, 0})}, {0, 1, exact_list({1, -1})}, {1, 0, exact_list({1, 0})}});
    std::string body =
        "Q(0) = (0, 0), Q'(0) = (1, -1), Q(1) = (1, 0): three conditions, a "
        "quadratic\n";
    for (std::size_t d = 0; d < 2; ++d) {
      std::vector<rational> cs;
      for (std::size_t j = 0; j < q.order(); ++j) cs.push_back(q.coefficient(0, j, d));
      body += fmt::format("  {}(u) = {}\n", d == 0 ? "x" : "y", polynomial_text(cs));
    }
    g.exercise("A segment from boundary conditions", "(library: segment_from_conditions)", body);
  }
  {
    const auto p = exact_list({0, 0, 0, 2, 1, 3, 3, 4});
    const auto s = cardinal<rational>(std::span<const rational>(p), 2, rational(3));
    const auto q = s.segment(1);
    std::vector<rational> t2(2);
    for (std::size_t i = 0; i < 2; ++i)
      t2[i] = rational(3) * q.a[i] + rational(2) * q.b[i] + q.c[i];
    g.exercise(
        "Cardinal spline segment from P<sub>1</sub> to P<sub>2</sub>, tension t = 3",
        "splinekit segment --method cardinal --points \"0,0;0,2;1,3;3,4\" --index 1 "
        "--tension 3 --exact",
        fmt::format("P'_1 = {}, P'_2 = {}\nQ(u) = a u^3 + b u^2 + c u + d with\n  a = {}\n  b = "
                    "{}\n  c = {}\n  d = {}\n",
                    vec(q.c), vec(t2), vec(q.a), vec(q.b), vec(q.c), vec(q.d)));
  }
  {
    const auto p = exact_list({0, 0, 0, 2, 1, 3, 3, 4});
    const auto s = cubic_spline_curve<rational>(
        std::span<const rational>(p), 2, parameterization::uniform, cubic_end<rational>::natural(),
        cubic_end<rational>::natural());
    std::string body = "Q''= 0 at both ends; segment k on u in [0, 1]:\n";
    for (std::size_t k = 0; k < s.segments(); ++k) {
      std::vector<std::string> parts;
      for (std::size_t d = 0; d < 2; ++d) {
        std::vector<rational> cs;
        for (std::size_t j = 0; j < 4; ++j) cs.push_back(s.coefficient(k, j, d));
        parts.push_back(fmt::format("{}(u) = {}", d == 0 ? "x" : "y", polynomial_text(cs)));
      }
      body += fmt::format("  Q_{}: {}\n       {}\n", k, parts[0], parts[1]);
    }
    g.exercise("Natural cubic spline through the same four points",
               "splinekit interpolate --method cubic --bc-start natural --bc-end natural "
               "examples/data/cardinal_exercise.csv",
               body);
  }
}

void run(const gallery_options& o) {
  gallery g(o.data);
  const auto doc = [&](const std::string& name) { return read_document(g.example(name)).shape; };
  const auto pts = [&](const std::string& name) { return read_points(g.example(name)); };
  const auto one = [](const std::string& title, const std::string& sub, const curve& c,
                      bool basis) {
    plot_options po;
    po.title = title;
    po.subtitle = sub;
    po.basis = basis;
    po.height = basis ? 700 : 540;
    return plot_svg({plot_layer{c, "", true, true, true}}, po);
  };
  g.figure("bspline_uniform.svg", "Cubic B-spline on uniform knots 0..9: domain [3, 6]",
           one("B-spline, uniform knots", "degree 3, knots 0, 1, ..., 9",
               doc("bspline_uniform.json"), true));
  g.figure("bspline_clamped.svg",
           "Cubic B-spline on clamped knots: it starts and ends at its end control points",
           one("B-spline, clamped knots", "degree 3, knots 0,0,0,0,1,2,3,3,3,3",
               doc("bspline_clamped.json"), true));
  g.figure("bspline_repeated.svg",
           "A knot of multiplicity 3 = degree: the cubic interpolates P3 and is only C0 there",
           one("B-spline, repeated knot", "degree 3, knots 0,0,0,0,1,1,1,2,3,3,3,3",
               doc("bspline_repeated.json"), true));
  g.figure("nurbs_circle.svg", "The exact NURBS circle: 9 control points, weights 1 and 1/sqrt 2",
           one("NURBS circle", "degree 2, rational", doc("nurbs_circle.json"), true));
  const auto cur = pts("points.csv");
  const std::span<const double> cp(cur.values);
  {
    const auto s =
        cubic_spline_curve<double>(cp, 2, parameterization::uniform, cubic_end<double>::natural(),
                                   cubic_end<double>::natural());
    g.figure("natural_cubic.svg", "Natural cubic spline: C2, Q'' = 0 at both ends",
             one("Natural cubic spline", "uniform parameters, 7 points", s, false));
  }
  const auto ex = pts("cardinal_exercise.csv");
  const std::span<const double> ep(ex.values);
  {
    const std::vector<double> tangents{1, 0, 1, 0, 1, 0, 1, 0};
    const hermite_spline<double> h(ep, std::span<const double>(tangents), 2);
    const std::vector<double> tangents2{0, 3, 0, 3, 0, 3, 0, 3};
    const hermite_spline<double> h2(ep, std::span<const double>(tangents2), 2);
    plot_options po;
    po.title = "Hermite splines";
    po.subtitle = "the exercise's points, two sets of given tangents";
    g.figure("hermite.svg", "Hermite: the same points with given tangents (1, 0) or (0, 3)",
             plot_svg({plot_layer{to_ppoly(h), "tangents (1, 0)", false, false, true},
                       plot_layer{to_ppoly(h2), "tangents (0, 3)", false, false, true}},
                      po));
  }
  {
    std::vector<plot_layer> layers;
    for (const double t : {-1.0, 0.0, 0.5, 3.0})
      layers.push_back({to_ppoly(cardinal<double>(ep, 2, t)),
                        fmt::format("t = {}{}", t, t == 3.0 ? " (the exercise)" : ""), false, false,
                        true});
    plot_options po;
    po.title = "Cardinal splines";
    po.subtitle = "P0 = (0,0), P1 = (0,2), P2 = (1,3), P3 = (3,4); tension t";
    g.figure("cardinal.svg", "Cardinal splines at tensions -1, 0 (Catmull-Rom), 0.5 and 3",
             plot_svg(layers, po));
  }
  {
    std::vector<plot_layer> layers;
    for (const auto& [a, name] :
         std::vector<std::pair<double, std::string>>{{0.0, "uniform (alpha 0)"},
                                                     {0.5, "centripetal (alpha 1/2)"},
                                                     {1.0, "chordal (alpha 1)"}}) {
      catmull_rom_options<double> co;
      co.alpha = a;
      layers.push_back({to_ppoly(catmull_rom<double>(cp, 2, co)), name, false, false, true});
    }
    plot_options po;
    po.title = "Catmull-Rom splines";
    po.subtitle = "the same 7 points, three parameterizations";
    g.figure("catmull_rom.svg", "Catmull-Rom: uniform, centripetal and chordal parameters",
             plot_svg(layers, po));
  }
  {
    const auto z = pts("tcb_points.csv");
    const std::span<const double> zp(z.values);
    std::vector<plot_layer> layers;
    struct tcb {
      double t, c, b;
    };
    for (const auto& v : {tcb{0, 0, 0}, tcb{0.5, 0, 0}, tcb{0, -1, 0}, tcb{0, 0, 1}})
      layers.push_back({to_ppoly(kochanek_bartels<double>(zp, 2, v.t, v.c, v.b)),
                        fmt::format("T = {}, C = {}, B = {}", v.t, v.c, v.b), false, false, true});
    plot_options po;
    po.title = "Kochanek-Bartels (TCB) splines";
    po.subtitle = "tension, continuity and bias varied";
    g.figure("kochanek_bartels.svg",
             "Kochanek-Bartels: T = C = B = 0 is Catmull-Rom; C = -1 gives corners; B shifts "
             "the turn",
             plot_svg(layers, po));
  }
  {
    const auto f = pts("function.csv");
    std::vector<double> x, y;
    for (std::size_t i = 0; i < f.size(); ++i) {
      x.push_back(f.at(i, 0));
      y.push_back(f.at(i, 1));
    }
    const std::span<const double> xs(x), ys(y);
    plot_options po;
    po.title = "Functions y(x): cubic, PCHIP, Akima";
    po.subtitle = "PCHIP and Akima do not overshoot the flat stretch";
    g.figure("monotone.svg", "Function interpolation: not-a-knot cubic vs PCHIP and Akima",
             plot_svg({plot_layer{cubic_spline<double>(xs, ys, 1), "cubic (not-a-knot)", false,
                                  false, true},
                       plot_layer{pchip<double>(xs, ys, 1), "pchip", false, false, true},
                       plot_layer{akima<double>(xs, ys, 1), "akima", false, false, true}},
                      po));
  }
  g.figure("basis_exercise.svg", "The exercise's B_{0,2} on [0, 1, 2, 3, 4], with B_1 and B_2",
           plot_basis_svg({0, 1, 2, 3, 4}, 1, 0, "Basis functions of order 2 on [0, 1, 2, 3, 4]"));
  g.figure("basis_tripled.svg", "Tripled knot 0: B_0 vanishes (no weight for P_0)",
           plot_basis_svg({0, 0, 0, 1, 2}, 1, -1, "Order 2 on [0, 0, 0, 1, 2]: B_0 = 0"));
  add_exercises(g);
  write_directory(o.output, g.files());
  std::string where = o.output;
  std::error_code ec;
  const auto abs = std::filesystem::absolute(o.output, ec);
  if (!ec) where = abs.string();
  std::cout << fmt::format("gallery written to {}\n",
                           (std::filesystem::path(where) / "index.html").string());
}

}  // namespace

void register_gallery_command(CLI::App& app) {
  auto o = std::make_shared<gallery_options>();
  auto* sub = app.add_subcommand(
      "gallery", "index.html with one SVG per family and the scope text's exercises, exactly");
  sub->add_option("-o,--output", o->output, "output directory (created if needed)")
      ->required()
      ->type_name("DIR");
  sub->add_option("--data", o->data,
                  "read the examples from DIR instead of the copies compiled into the tool")
      ->type_name("DIR");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
