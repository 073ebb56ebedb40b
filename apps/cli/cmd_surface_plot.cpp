// SPDX-License-Identifier: MIT
// splinekit surface plot DOC -o out.svg|png: a 3-D surface in a fixed oblique view — flat
// shaded triangles of a tessellation and the u and v iso-curves, drawn back to front (a
// painter's algorithm: each triangle and each iso-curve segment sorted by depth, the curves
// nudged towards the viewer so that they sit on their face). PNG through rsvg-convert.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <splinekit/surface_mesh.hpp>

#include "common.hpp"
#include "plot.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_plot_options {
  std::string document;
  std::string output;
  int iso = 10;
  bool no_shade = false;
  bool edges = false;
  std::optional<double> tolerance;
  std::string title;
  int width = 720, height = 540;
};

using vec = std::array<double, 3>;

double dot(const vec& a, const vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The fixed view: azimuth -50 degrees, elevation 25 degrees, z up.
struct view {
  vec right, up, towards;  // towards: from the scene to the viewer
  view() {
    const double az = -50 * std::numbers::pi / 180, el = 25 * std::numbers::pi / 180;
    towards = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    right = {-std::sin(az), std::cos(az), 0};
    up = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
  }
};

struct item {
  double depth;
  bool line;
  std::array<vec, 3> p;  // triangle corners, or a segment's two ends
  double shade;
};

std::string picture(const surface& shape, const surface_plot_options& o) {
  const view V;
  std::vector<item> items;
  std::visit(
      [&](const auto& s) {
        if (s.dim() != 3)
          throw data_error(
              fmt::format("surface plot needs a 3-D surface, this one has dim {}", s.dim()));
        // Size from the control net: the tessellation tolerance is 1/200 of it.
        vec lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
        const auto cp = s.control_points();
        for (std::size_t i = 0; i < cp.size(); i += 3)
          for (std::size_t k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], cp[i + k]);
            hi[k] = std::max(hi[k], cp[i + k]);
          }
        const double size =
            std::max(std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]), 1e-300);
        if (!o.no_shade) {
          const auto m = tessellate(s, o.tolerance.value_or(size / 200),
                                    {.normals = false, .weld = false, .max_vertices = 200'000});
          const vec light{0.3, -0.5, 0.81};
          for (const auto& t : m.triangles) {
            const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
            const vec e{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                f{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            vec n{e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
            const double len = std::hypot(n[0], n[1], n[2]);
            if (!(len > 0)) continue;
            for (auto& x : n) x /= len;
            if (dot(n, V.towards) < 0)
              for (auto& x : n) x = -x;  // two-sided
            const vec mid{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3,
                          (a[2] + b[2] + c[2]) / 3};
            items.push_back(
                {dot(mid, V.towards), false, {a, b, c}, 0.3 + 0.7 * std::max(0.0, dot(n, light))});
          }
        }
        // Iso-curves: o.iso + 1 lines in u and in v, 120 segments each.
        const auto du = s.domain_u(), dv = s.domain_v();
        const double nudge = size * 1e-2;
        auto curve = [&](bool along_u, double c) {
          vec prev{};
          for (int k = 0; k <= 120; ++k) {
            const double t = k / 120.0;
            const double u = along_u ? du.lo + (du.hi - du.lo) * t : c;
            const double v = along_u ? c : dv.lo + (dv.hi - dv.lo) * t;
            vec p;
            s.eval(u, v, std::span<double>(p), 0, 0, boundary::clamp);
            if (k > 0) {
              const vec mid{(p[0] + prev[0]) / 2, (p[1] + prev[1]) / 2, (p[2] + prev[2]) / 2};
              items.push_back({dot(mid, V.towards) + nudge, true, {prev, p, p}, 0});
            }
            prev = p;
          }
        };
        for (int i = 0; o.iso > 0 && i <= o.iso; ++i) {
          curve(true, dv.lo + (dv.hi - dv.lo) * i / o.iso);
          curve(false, du.lo + (du.hi - du.lo) * i / o.iso);
        }
      },
      shape);
  std::stable_sort(items.begin(), items.end(),
                   [](const item& a, const item& b) { return a.depth < b.depth; });
  // Screen: fit the projected items into the picture with a margin; y grows downwards.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& it : items)
    for (const auto& p : it.p) {
      x0 = std::min(x0, dot(p, V.right));
      x1 = std::max(x1, dot(p, V.right));
      y0 = std::min(y0, dot(p, V.up));
      y1 = std::max(y1, dot(p, V.up));
    }
  const double top = o.title.empty() ? 20 : 50, margin = 20;
  const double sc = std::min((o.width - 2 * margin) / std::max(x1 - x0, 1e-300),
                             (o.height - top - margin) / std::max(y1 - y0, 1e-300));
  const double ox = (o.width - sc * (x1 - x0)) / 2,
               oy = top + (o.height - top - margin - sc * (y1 - y0)) / 2;
  auto X = [&](const vec& p) { return ox + sc * (dot(p, V.right) - x0); };
  auto Y = [&](const vec& p) { return oy + sc * (y1 - dot(p, V.up)); };
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      o.width, o.height);
  if (!o.title.empty())
    svg += fmt::format(
        "<text x=\"{}\" y=\"32\" font-family=\"sans-serif\" font-size=\"18\" "
        "text-anchor=\"middle\">{}</text>\n",
        o.width / 2, o.title);
  for (const auto& it : items) {
    if (it.line) {
      svg += fmt::format(
          "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#1b2a4a\" "
          "stroke-width=\"0.9\"/>\n",
          X(it.p[0]), Y(it.p[0]), X(it.p[1]), Y(it.p[1]));
    } else {
      const int r = static_cast<int>(90 * it.shade + 40), g = static_cast<int>(150 * it.shade + 40),
                b = static_cast<int>(200 * it.shade + 50);
      const std::string col = fmt::format("rgb({},{},{})", r, g, b);
      // The stroke in the fill's colour closes the hairline gaps of anti-aliasing; --edges
      // draws the triangles' edges darker instead.
      const std::string edge = o.edges ? fmt::format("rgb({},{},{})", r / 2, g / 2, b / 2) : col;
      svg += fmt::format(
          "<polygon points=\"{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}\" fill=\"{}\" stroke=\"{}\" "
          "stroke-width=\"0.6\"/>\n",
          X(it.p[0]), Y(it.p[0]), X(it.p[1]), Y(it.p[1]), X(it.p[2]), Y(it.p[2]), col, edge);
    }
  }
  svg += "</svg>\n";
  return svg;
}

void run(const surface_plot_options& o) {
  if (o.width < 100 || o.height < 100 || o.width > 10000 || o.height > 10000)
    throw usage_error("--width and --height must lie in 100..10000");
  if (o.iso < 0 || o.iso > 200)
    throw usage_error(fmt::format("--iso {}: must lie in 0..200", o.iso));
  if (o.tolerance && !(*o.tolerance > 0))
    throw usage_error(fmt::format("--tolerance {}: must be positive", *o.tolerance));
  const bool png = png_output(o.output);
  const surface_document doc = load_surface_document(o.document);
  write_picture(o.output, picture(doc.shape, o), png);
}

}  // namespace

void register_surface_plot_command(CLI::App& group) {
  auto o = std::make_shared<surface_plot_options>();
  auto* sub = group.add_subcommand(
      "plot", "SVG (or PNG) of a 3-D surface: shaded triangles and iso-curves, oblique view");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  sub->add_option("-o,--output", o->output, "SVG file (or .png with rsvg-convert); default stdout")
      ->type_name("FILE");
  sub->add_option("--iso", o->iso, "N: N + 1 iso-curves per direction (default 10; 0: none)");
  add_number_option(sub, "--tolerance", o->tolerance,
                    "chord tolerance of the shaded triangles (default 1/200 of the net's size)");
  sub->add_flag("--edges", o->edges, "draw the triangles' edges (the tessellation)");
  sub->add_flag("--no-shade", o->no_shade, "iso-curves only (no shaded faces, no hiding)");
  sub->add_option("--title", o->title, "title text");
  sub->add_option("--width", o->width, "width in pixels (default 720)");
  sub->add_option("--height", o->height, "height in pixels (default 540)");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
