// SPDX-License-Identifier: MIT
#include "plot.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <splinekit/basis.hpp>

#include "common.hpp"

namespace splinekit::cli {

namespace {

using pt = std::array<double, 2>;

constexpr const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                   "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};
const char* color(std::size_t i) { return palette[i % (sizeof palette / sizeof palette[0])]; }

std::string esc(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double x) { return fmt::format("{:.2f}", x); }

/// A short label for a parameter value: round-trip when short, else 4 significant digits.
std::string short_number(double x) {
  std::string s = format_number(x);
  if (s.size() > 6) s = fmt::format("{:.4g}", x);
  return s;
}

struct box {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  void add(const pt& p) {
    x0 = std::min(x0, p[0]);
    x1 = std::max(x1, p[0]);
    y0 = std::min(y0, p[1]);
    y1 = std::max(y1, p[1]);
  }
  [[nodiscard]] bool valid() const { return x0 <= x1 && y0 <= y1; }
};

/// A rectangle of the picture and the world box it shows.
struct frame {
  double px0, px1, py0, py1;  // pixels: left, right, top, bottom
  box w;
  void fit(box b, bool equal_aspect, double pad) {
    if (!b.valid()) b = {0, 1, 0, 1};
    if (b.x1 - b.x0 < 1e-12 * (1 + std::fabs(b.x0))) {
      b.x0 -= 0.5;
      b.x1 += 0.5;
    }
    if (b.y1 - b.y0 < 1e-12 * (1 + std::fabs(b.y0))) {
      b.y0 -= 0.5;
      b.y1 += 0.5;
    }
    const double dx = (b.x1 - b.x0) * pad, dy = (b.y1 - b.y0) * pad;
    b = {b.x0 - dx, b.x1 + dx, b.y0 - dy, b.y1 + dy};
    if (equal_aspect) {
      const double sx = (px1 - px0) / (b.x1 - b.x0), sy = (py1 - py0) / (b.y1 - b.y0);
      if (sx > sy) {
        const double extra = ((px1 - px0) / sy - (b.x1 - b.x0)) / 2;
        b.x0 -= extra;
        b.x1 += extra;
      } else {
        const double extra = ((py1 - py0) / sx - (b.y1 - b.y0)) / 2;
        b.y0 -= extra;
        b.y1 += extra;
      }
    }
    w = b;
  }
  [[nodiscard]] double x(double v) const { return px0 + (v - w.x0) / (w.x1 - w.x0) * (px1 - px0); }
  [[nodiscard]] double y(double v) const { return py1 - (v - w.y0) / (w.y1 - w.y0) * (py1 - py0); }
  [[nodiscard]] std::string xy(const pt& p) const { return num(x(p[0])) + "," + num(y(p[1])); }
};

std::vector<double> ticks(double lo, double hi) {
  const double range = hi - lo;
  if (!(range > 0)) return {lo};
  const double raw = range / 6;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

class svg {
 public:
  svg(int w, int h) : w_(w), h_(h) {}
  void add(const std::string& s) { body_ += s + "\n"; }
  [[nodiscard]] std::string str() const {
    return fmt::format(
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
               "viewBox=\"0 0 {0} {1}\" font-family=\"Helvetica, Arial, sans-serif\" "
               "font-size=\"12\">\n",
               w_, h_) +
           "<style>.curve{fill:none;stroke-width:2.5;stroke-linejoin:round}"
           ".poly{fill:none;stroke:#666;stroke-width:1;stroke-dasharray:5 4}"
           ".cp{fill:#fff;stroke:#444;stroke-width:1.2}.hull{stroke:none;opacity:0.07}"
           ".knot{stroke:#000;stroke-width:1}.axis{stroke:#444;stroke-width:1;fill:none}"
           ".grid{stroke:#ececec;stroke-width:1}.tick{fill:#555;font-size:11px}"
           ".label{fill:#333;font-size:11px}.title{font-size:16px;font-weight:bold;fill:#222}"
           ".sub{font-size:12px;fill:#555}.legend{font-size:12px;fill:#222}</style>\n" +
           fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"#fff\"/>\n", w_, h_) + body_ +
           "</svg>\n";
  }

 private:
  int w_, h_;
  std::string body_;
};

std::string polyline(const frame& f, const std::vector<pt>& p, const std::string& cls,
                     const std::string& style) {
  std::string s = "<polyline class=\"" + cls + "\" points=\"";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? " " : "") + f.xy(p[i]);
  return s + "\"" + (style.empty() ? "" : " style=\"" + style + "\"") + "/>";
}

void axes(svg& out, const frame& f, bool grid, const std::string& xlabel,
          const std::string& ylabel) {
  for (const double t : ticks(f.w.x0, f.w.x1)) {
    if (grid)
      out.add(fmt::format("<line class=\"grid\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>",
                          num(f.x(t)), num(f.py0), num(f.py1)));
    out.add(fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                        num(f.x(t)), num(f.py1 + 14), short_number(t)));
  }
  for (const double t : ticks(f.w.y0, f.w.y1)) {
    if (grid)
      out.add(fmt::format("<line class=\"grid\" x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>",
                          num(f.y(t)), num(f.px0), num(f.px1)));
    out.add(fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
                        num(f.px0 - 5), num(f.y(t) + 4), short_number(t)));
  }
  out.add(fmt::format("<rect class=\"axis\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/>",
                      num(f.px0), num(f.py0), num(f.px1 - f.px0), num(f.py1 - f.py0)));
  if (!xlabel.empty())
    out.add(fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                        num((f.px0 + f.px1) / 2), num(f.py1 + 30), esc(xlabel)));
  if (!ylabel.empty())
    out.add(
        fmt::format("<text class=\"label\" x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" "
                    "transform=\"rotate(-90 {0} {1})\">{2}</text>",
                    num(f.px0 - 38), num((f.py0 + f.py1) / 2), esc(ylabel)));
}

/// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<pt> hull(std::vector<pt> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto cross = [](const pt& o, const pt& a, const pt& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<pt> h(2 * p.size());
  std::size_t k = 0;
  for (const auto& q : p) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// Knots of the B-spline form (Bézier: clamped on [0, 1]); empty for ppoly.
std::vector<double> form_knots(const curve& c, int& degree) {
  degree = curve_degree(c);
  if (const auto* b = std::get_if<bspline<double>>(&c)) return b->knots().vector();
  if (const auto* n = std::get_if<nurbs<double>>(&c)) return n->knots().vector();
  if (const auto* z = std::get_if<bezier<double>>(&c)) {
    std::vector<double> t(z->size(), 0.0);
    t.insert(t.end(), z->size(), 1.0);
    return t;
  }
  return {};
}

/// Where each control point sits in a 1-D graph: Greville abscissae.
std::vector<double> greville(const std::vector<double>& t, int p, std::size_t n) {
  std::vector<double> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (p == 0) {
      g[i] = (t[i] + t[i + 1]) / 2;
      continue;
    }
    double s = 0;
    for (std::size_t j = 1; j <= static_cast<std::size_t>(p); ++j) s += t[i + j];
    g[i] = s / p;
  }
  return g;
}

/// The curve's points for drawing: (x, y) or, in 1-D, (u, x(u)); dense per span.
std::vector<pt> sample(const curve& c, bool graph) {
  const auto br = curve_breakpoints(c);
  const auto d = curve_domain(c);
  std::vector<double> us;
  const std::size_t per = std::max<std::size_t>(8, 480 / std::max<std::size_t>(1, br.size() - 1));
  std::vector<double> b = br;
  if (b.size() < 2) b = {d.lo, d.hi};
  for (std::size_t k = 0; k + 1 < b.size(); ++k)
    for (std::size_t j = 0; j < per; ++j)
      us.push_back(b[k] + (b[k + 1] - b[k]) * static_cast<double>(j) / static_cast<double>(per));
  us.push_back(d.hi);
  std::vector<pt> out;
  for (const double u : us) {
    const auto p = curve_eval(c, u);
    out.push_back(graph ? pt{u, p[0]} : pt{p[0], p.size() > 1 ? p[1] : 0.0});
  }
  return out;
}

std::vector<pt> control_points_2d(const curve& c, bool graph) {
  const auto cp = curve_control_points(c);
  const std::size_t dim = curve_dim(c);
  std::vector<pt> out;
  if (cp.empty()) return out;
  const std::size_t n = cp.size() / dim;
  std::vector<double> g;
  if (graph) {
    int p = 0;
    const auto t = form_knots(c, p);
    g = greville(t, p, n);
  }
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(graph ? pt{g[i], cp[i * dim]} : pt{cp[i * dim], dim > 1 ? cp[i * dim + 1] : 0.0});
  return out;
}

/// Values of all basis functions of degree p on t at u (rational with weights), by the
/// library's recursion and span rule.
std::vector<double> basis_row(const std::vector<double>& t, int p, double u,
                              const std::vector<double>& weights) {
  auto v = basis_values(std::span<const double>(t), p, u);
  if (weights.empty()) return v;
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i) sum += v[i] *= weights[i];
  if (sum > 0)
    for (auto& x : v) x /= sum;
  return v;
}

void draw_basis(svg& out, frame f, const std::vector<double>& t, int p, int highlight,
                const std::vector<double>& weights, double lo, double hi, bool shade_domain) {
  const std::size_t n = t.size() - static_cast<std::size_t>(p) - 1;
  f.fit({lo, hi, 0, 1}, false, 0.0);
  f.w.y1 = 1.08;
  f.w.y0 = -0.02;
  if (shade_domain && t[static_cast<std::size_t>(p)] < t[n]) {
    const double a = std::max(lo, t[static_cast<std::size_t>(p)]), b = std::min(hi, t[n]);
    out.add(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f3f6fb\"/>",
                        num(f.x(a)), num(f.py0), num(f.x(b) - f.x(a)), num(f.py1 - f.py0)));
    out.add(
        fmt::format("<text class=\"sub\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">domain "
                    "[{}, {}]</text>",
                    num((f.x(a) + f.x(b)) / 2), num(f.py0 + 14), short_number(a), short_number(b)));
  }
  axes(out, f, true, "u", "");
  constexpr int samples = 400;
  std::vector<std::vector<pt>> curves(n);
  for (int s = 0; s <= samples; ++s) {
    const double u = lo + (hi - lo) * s / samples;
    const auto row = basis_row(t, p, u, weights);
    for (std::size_t i = 0; i < n; ++i) curves[i].push_back({u, row[i]});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const bool bold = highlight < 0 || static_cast<std::size_t>(highlight) == i;
    out.add(polyline(f, curves[i], "curve",
                     fmt::format("stroke:{};stroke-width:{};opacity:{}", color(i),
                                 bold ? (highlight < 0 ? 2 : 3.5) : 1.5, bold ? 1 : 0.45)));
    const auto peak = std::max_element(curves[i].begin(), curves[i].end(),
                                       [](const pt& a, const pt& b) { return a[1] < b[1]; });
    if (peak != curves[i].end() && (*peak)[1] > 0.02 && n <= 24)
      out.add(
          fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" "
                      "style=\"fill:{};font-size:11px;font-weight:bold\">B{}</text>",
                      num(f.x((*peak)[0])), num(f.y((*peak)[1]) - 5), color(i), i));
  }
  // Knots as ticks on the axis, with their multiplicity.
  for (std::size_t i = 0; i < t.size();) {
    std::size_t j = i;
    while (j < t.size() && t[j] == t[i]) ++j;
    if (t[i] >= lo && t[i] <= hi) {
      const double x = f.x(t[i]);
      out.add(fmt::format("<line class=\"knot\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>",
                          num(x), num(f.py1), num(f.py1 - 8)));
      if (j - i > 1)
        out.add(
            fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">"
                        "&#215;{}</text>",
                        num(x), num(f.py1 - 11), j - i));
    }
    i = j;
  }
}

void title(svg& out, const std::string& t, const std::string& sub, int width) {
  if (!t.empty())
    out.add(fmt::format("<text class=\"title\" x=\"{}\" y=\"24\" text-anchor=\"middle\">{}</text>",
                        width / 2, esc(t)));
  if (!sub.empty())
    out.add(fmt::format("<text class=\"sub\" x=\"{}\" y=\"42\" text-anchor=\"middle\">{}</text>",
                        width / 2, esc(sub)));
}

}  // namespace

std::string plot_svg(const std::vector<plot_layer>& layers, const plot_options& o) {
  svg out(o.width, o.height);
  title(out, o.title, o.subtitle, o.width);
  const bool graph = !layers.empty() && curve_dim(layers.front().shape) == 1;
  const bool basis_panel = o.basis && !layers.empty() && curve_dim(layers.front().shape) > 0 &&
                           !std::holds_alternative<ppoly<double>>(layers.front().shape);
  const double top = o.title.empty() ? 16 : (o.subtitle.empty() ? 40 : 56);
  const double bottom = o.height - 40.0;
  const double split = basis_panel ? top + (bottom - top) * 0.64 : bottom;
  frame f{60, o.width - 20.0, top, split, {}};
  box b;
  std::vector<std::vector<pt>> samples, controls;
  for (const auto& l : layers) {
    samples.push_back(sample(l.shape, graph));
    controls.push_back(l.control_polygon || l.hull ? control_points_2d(l.shape, graph)
                                                   : std::vector<pt>{});
    for (const auto& p : samples.back()) b.add(p);
    for (const auto& p : controls.back()) b.add(p);
  }
  f.fit(b, !graph, 0.06);
  axes(out, f, true, graph ? "u" : "x", graph ? "x(u)" : "y");
  // Clip the drawing to the frame so extreme control points cannot spill over the labels.
  out.add(
      fmt::format("<clipPath id=\"frame\"><rect x=\"{}\" y=\"{}\" width=\"{}\" "
                  "height=\"{}\"/></clipPath>\n<g clip-path=\"url(#frame)\">",
                  num(f.px0), num(f.py0), num(f.px1 - f.px0), num(f.py1 - f.py0)));
  for (std::size_t li = 0; li < layers.size(); ++li) {
    const auto& l = layers[li];
    const auto& cps = controls[li];
    if (l.hull && !cps.empty()) {
      int p = 0;
      const auto t = form_knots(l.shape, p);
      const std::size_t n = cps.size();
      const auto pu = static_cast<std::size_t>(p);
      for (std::size_t k = pu; k < n; ++k) {  // span k: control points k-p..k
        if (!(t[k] < t[k + 1])) continue;
        const auto h = hull(std::vector<pt>(cps.begin() + static_cast<std::ptrdiff_t>(k - pu),
                                            cps.begin() + static_cast<std::ptrdiff_t>(k + 1)));
        if (h.size() < 3) continue;
        std::string s =
            "<polygon class=\"hull\" style=\"fill:" + std::string(color(li)) + "\" points=\"";
        for (std::size_t i = 0; i < h.size(); ++i) s += (i ? " " : "") + f.xy(h[i]);
        out.add(s + "\"/>");
      }
    }
    if (l.control_polygon && !cps.empty()) out.add(polyline(f, cps, "poly", ""));
  }
  for (std::size_t li = 0; li < layers.size(); ++li)
    out.add(polyline(f, samples[li], "curve", fmt::format("stroke:{}", color(li))));
  for (std::size_t li = 0; li < layers.size(); ++li) {
    const auto& l = layers[li];
    if (l.knots) {
      const auto br = curve_breakpoints(l.shape);
      for (const double u : br) {
        const auto p = curve_eval(l.shape, u);
        const pt q = graph ? pt{u, p[0]} : pt{p[0], p.size() > 1 ? p[1] : 0.0};
        out.add(
            fmt::format("<rect x=\"{}\" y=\"{}\" width=\"7\" height=\"7\" "
                        "style=\"fill:{};stroke:#fff;stroke-width:1\"/>",
                        num(f.x(q[0]) - 3.5), num(f.y(q[1]) - 3.5), color(li)));
        if (o.knot_labels && layers.size() == 1 && br.size() <= 14)
          out.add(fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\">u={}</text>",
                              num(f.x(q[0]) + 6), num(f.y(q[1]) + 14), short_number(u)));
      }
    }
    if (l.control_polygon) {
      const auto& cps = controls[li];
      for (std::size_t i = 0; i < cps.size(); ++i) {
        out.add(fmt::format("<circle class=\"cp\" cx=\"{}\" cy=\"{}\" r=\"3.5\"/>",
                            num(f.x(cps[i][0])), num(f.y(cps[i][1]))));
        if (layers.size() == 1 && cps.size() <= 24)
          out.add(fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\">P{}</text>",
                              num(f.x(cps[i][0]) + 5), num(f.y(cps[i][1]) - 6), i));
      }
    }
  }
  out.add("</g>");
  // Legend.
  std::vector<std::pair<std::string, std::string>> items;  // (swatch svg, text)
  for (std::size_t li = 0; li < layers.size(); ++li)
    if (!layers[li].label.empty()) items.push_back({color(li), layers[li].label});
  const bool any_poly = std::any_of(layers.begin(), layers.end(), [&](const plot_layer& l) {
    return l.control_polygon && !curve_control_points(l.shape).empty();
  });
  const bool any_hull = std::any_of(layers.begin(), layers.end(), [&](const plot_layer& l) {
    return l.hull && !curve_control_points(l.shape).empty();
  });
  const bool any_knots =
      std::any_of(layers.begin(), layers.end(), [](const plot_layer& l) { return l.knots; });
  const std::size_t rows =
      items.size() + (any_poly ? 1 : 0) + (any_hull ? 1 : 0) + (any_knots ? 1 : 0);
  if (rows > 0) {
    const double lx = f.px0 + 10, ly = f.py0 + 10;
    std::size_t longest = 12;
    for (const auto& it : items) longest = std::max(longest, it.second.size());
    out.add(
        fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#fff\" "
                    "fill-opacity=\"0.85\" stroke=\"#ccc\"/>",
                    num(lx), num(ly), num(40 + 6.6 * static_cast<double>(longest)),
                    num(8 + 18.0 * static_cast<double>(rows))));
    double y = ly + 16;
    const auto row = [&](const std::string& swatch, const std::string& text) {
      out.add(swatch);
      out.add(fmt::format("<text class=\"legend\" x=\"{}\" y=\"{}\">{}</text>", num(lx + 32),
                          num(y + 4), esc(text)));
      y += 18;
    };
    for (const auto& [c, text] : items)
      row(fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" style=\"stroke:{};"
                      "stroke-width:2.5\"/>",
                      num(lx + 6), num(y), num(lx + 26), num(y), c),
          text);
    if (any_poly)
      row(fmt::format("<line class=\"poly\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>", num(lx + 6),
                      num(y), num(lx + 26), num(y)),
          "control polygon");
    if (any_hull)
      row(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"20\" height=\"10\" style=\"fill:{};"
                      "opacity:0.25\"/>",
                      num(lx + 6), num(y - 5), color(0)),
          "convex hulls of active points");
    if (any_knots)
      row(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"7\" height=\"7\" style=\"fill:{}\"/>",
                      num(lx + 12.5), num(y - 3.5), color(0)),
          "knots on the curve");
  }
  if (basis_panel) {
    int p = 0;
    const auto t = form_knots(layers.front().shape, p);
    std::vector<double> w;
    if (const auto* n = std::get_if<nurbs<double>>(&layers.front().shape))
      w.assign(n->weights().begin(), n->weights().end());
    const auto d = curve_domain(layers.front().shape);
    const frame g{60, o.width - 20.0, split + 46, bottom, {}};
    out.add(fmt::format("<text class=\"sub\" x=\"{}\" y=\"{}\">{}</text>", num(g.px0),
                        num(split + 40),
                        w.empty() ? fmt::format("B-spline basis functions of degree {}", p)
                                  : fmt::format("rational basis functions of degree {}", p)));
    draw_basis(out, g, t, p, -1, w, d.lo, d.hi, false);
  }
  return out.str();
}

std::string plot_basis_svg(const std::vector<double>& knots, int degree, int highlight,
                           const std::string& title_text) {
  const int width = 720, height = 400;
  svg out(width, height);
  const std::string t =
      title_text.empty()
          ? (highlight >= 0 ? fmt::format("B-spline basis function B_{},{} (degree {})", highlight,
                                          degree + 1, degree)
                            : fmt::format("B-spline basis functions of degree {} (order {})",
                                          degree, degree + 1))
          : title_text;
  std::vector<std::string> ks;
  for (const double k : knots) ks.push_back(short_number(k));
  title(out, t, "knots [" + join(ks, ", ") + "]", width);
  const frame f{60, width - 20.0, 60, height - 40.0, {}};
  draw_basis(out, f, knots, degree, highlight, {}, knots.front(), knots.back(), true);
  return out.str();
}

bool png_output(const std::string& output) {
  const bool png = output.size() >= 4 && output.compare(output.size() - 4, 4, ".png") == 0;
  if (png && std::system("command -v rsvg-convert >/dev/null 2>&1") != 0)
    throw usage_error(fmt::format(
        "{}: PNG output needs rsvg-convert, which is not installed; write an .svg file instead",
        output));
  return png;
}

void write_picture(const std::string& output, const std::string& svg, bool png) {
  if (!png) {
    write_output(output, svg);
    return;
  }
  const std::string tmp_svg = fmt::format("{}.tmp-{}.svg", output, static_cast<long>(getpid()));
  const std::string tmp_png = fmt::format("{}.tmp-{}.png", output, static_cast<long>(getpid()));
  write_output(tmp_svg, svg);
  const int rc =
      std::system(fmt::format("rsvg-convert -o '{}' '{}' 2>/dev/null", tmp_png, tmp_svg).c_str());
  std::remove(tmp_svg.c_str());
  if (rc != 0 || std::rename(tmp_png.c_str(), output.c_str()) != 0) {
    std::remove(tmp_png.c_str());
    throw data_error(fmt::format("{}: rsvg-convert could not write the PNG", output));
  }
}

}  // namespace splinekit::cli
