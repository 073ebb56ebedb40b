// SPDX-License-Identifier: MIT
#pragma once
// SVG path import: the path data grammar of SVG 1.1 (section 8.3: every command in absolute
// and relative form, implicit repeats, numbers like "1e-3-.5", arc flags without separators),
// elliptical arcs by the endpoint-to-centre conversion of appendix F.6.5 (radii scaled up as
// F.6.6 says), each arc split into pieces of at most 90 degrees, each piece an exact rational
// quadratic; and a scan of an SVG file's <path> elements.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <splinekit/detail/exchange_common.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace splinekit {
namespace detail::svg {

using detail::cat;

/// One Bézier piece in the plane: degree + 1 points (x, y) and weights.
struct piece {
  int degree = 1;
  std::vector<double> p;  // 2 (degree + 1)
  std::vector<double> w;  // degree + 1
};

/// Raises a (homogeneous) Bézier piece by one degree.
inline piece elevate(const piece& a) {
  const int n = a.degree;
  piece b;
  b.degree = n + 1;
  b.p.assign(2 * static_cast<std::size_t>(n + 2), 0);
  b.w.assign(static_cast<std::size_t>(n + 2), 0);
  for (int i = 0; i <= n + 1; ++i) {
    const double t = static_cast<double>(i) / (n + 1);
    double hw = 0, hx = 0, hy = 0;
    if (i > 0) {
      const auto k = static_cast<std::size_t>(i - 1);
      hw += t * a.w[k];
      hx += t * a.w[k] * a.p[2 * k];
      hy += t * a.w[k] * a.p[2 * k + 1];
    }
    if (i <= n) {
      const auto k = static_cast<std::size_t>(i);
      hw += (1 - t) * a.w[k];
      hx += (1 - t) * a.w[k] * a.p[2 * k];
      hy += (1 - t) * a.w[k] * a.p[2 * k + 1];
    }
    const auto j = static_cast<std::size_t>(i);
    b.w[j] = hw;
    b.p[2 * j] = hx / hw;
    b.p[2 * j + 1] = hy / hw;
  }
  // The ends are the same points: keep them bit for bit.
  b.p[0] = a.p[0];
  b.p[1] = a.p[1];
  b.p[b.p.size() - 2] = a.p[a.p.size() - 2];
  b.p[b.p.size() - 1] = a.p[a.p.size() - 1];
  return b;
}

/// The pieces of one subpath as one curve: raised to the highest degree, joined at knots
/// 0, 1, ..., S with multiplicity `degree` (C0).
inline exchange_curve assemble(std::vector<piece> pieces, bool closed) {
  int p = 1;
  bool rational = false;
  for (const auto& s : pieces) {
    p = std::max(p, s.degree);
    for (const double w : s.w) rational = rational || w != 1;
  }
  exchange_curve c;
  c.degree = p;
  c.dim = 2;
  c.closed = closed;
  for (std::size_t s = 0; s < pieces.size(); ++s) {
    while (pieces[s].degree < p) pieces[s] = elevate(pieces[s]);
    const std::size_t first = s == 0 ? 0 : 1;
    for (std::size_t i = first; i <= static_cast<std::size_t>(p); ++i) {
      c.control_points.push_back(pieces[s].p[2 * i]);
      c.control_points.push_back(pieces[s].p[2 * i + 1]);
      if (rational) c.weights.push_back(pieces[s].w[i]);
    }
  }
  const auto pp = static_cast<std::size_t>(p);
  c.knots.assign(pp + 1, 0.0);
  for (std::size_t s = 1; s < pieces.size(); ++s) c.knots.insert(c.knots.end(), pp, double(s));
  c.knots.insert(c.knots.end(), pp + 1, static_cast<double>(pieces.size()));
  return c;
}

/// cos t and sin t, exact (0, 1, -1) where t is a multiple of 90 degrees to a few ulps: an
/// axis-aligned arc's points then land on the axes exactly (cos(pi/2) rounds to 6e-17).
inline void exact_cos_sin(double t, double& c, double& s) {
  const double q = t / (std::numbers::pi / 2);
  const double k = std::round(q);
  if (std::abs(q - k) <= 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(q))) {
    const long long m = ((static_cast<long long>(k) % 4) + 4) % 4;
    c = m == 0 ? 1 : (m == 2 ? -1 : 0);
    s = m == 1 ? 1 : (m == 3 ? -1 : 0);
    return;
  }
  c = std::cos(t);
  s = std::sin(t);
}

/// Appends the arc from (x1, y1) to (x2, y2) (SVG's parameters) as rational quadratic pieces.
inline void arc(std::vector<piece>& out, double x1, double y1, double rx, double ry, double phi_deg,
                bool large, bool sweep, double x2, double y2) {
  if (x1 == x2 && y1 == y2) return;  // F.6.2: no arc at all
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0 || ry == 0) {  // a straight line
    out.push_back({1, {x1, y1, x2, y2}, {1, 1}});
    return;
  }
  const double phi = phi_deg * std::numbers::pi / 180;
  const double cp = std::cos(phi), sp = std::sin(phi);
  // Everything below is in units of the radii (ha, hb = the half chord over rx, ry), and the
  // halves are taken before the sums, so coordinates near the top of the double range do not
  // overflow in F.6.5's squares.
  const double dx = x1 / 2 - x2 / 2, dy = y1 / 2 - y2 / 2;
  const double x1p = cp * dx + sp * dy, y1p = -sp * dx + cp * dy;
  if (!std::isfinite(x1p / rx) || !std::isfinite(y1p / ry)) {
    // Radii negligible against the chord: scale both by the same power of two first, to
    // below half the chord (F.6.6 then scales them up to fit it; only their ratio matters).
    const int e =
        std::ilogb(std::max(std::abs(x1p), std::abs(y1p))) - std::ilogb(std::max(rx, ry)) - 2;
    rx = std::ldexp(rx, e);
    ry = std::ldexp(ry, e);
    if (rx == 0 || ry == 0) {  // the ratio of the radii is below the double range: a line
      out.push_back({1, {x1, y1, x2, y2}, {1, 1}});
      return;
    }
  }
  double ha = x1p / rx, hb = y1p / ry;
  const double len = std::hypot(ha, hb);
  if (len == 0) {  // the half chord underflows: the ends differ by a few subnormals
    out.push_back({1, {x1, y1, x2, y2}, {1, 1}});
    return;
  }
  double n = len;
  if (len > 1) {  // F.6.6: the radii scaled up until the ellipse just reaches both ends
    rx *= len;
    ry *= len;
    ha /= len;
    hb /= len;
    n = 1;
  }
  // F.6.5.2's centre in units of the radii: tc (hb, -ha) / n with tc = sqrt(1 - n^2), written
  // with the unit vector (oa, ob) so that no intermediate overflows when n is tiny.
  const double oa = hb / n, ob = ha / n;
  const double tc = (large == sweep ? -1 : 1) * std::sqrt(std::max(0.0, (1 - n) * (1 + n)));
  const double cxp = rx * (tc * oa), cyp = -(ry * (tc * ob));
  const double cx = cp * cxp - sp * cyp + (x1 / 2 + x2 / 2);
  const double cy = sp * cxp + cp * cyp + (y1 / 2 + y2 / 2);
  const double ux = ha - tc * oa, uy = hb + tc * ob;
  const double vx = -ha - tc * oa, vy = -hb + tc * ob;
  const double theta1 = std::atan2(uy, ux);
  double delta = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  if (!sweep && delta > 0) delta -= 2 * std::numbers::pi;
  if (sweep && delta < 0) delta += 2 * std::numbers::pi;
  const auto k =
      static_cast<int>(std::max(1.0, std::ceil(std::abs(delta) / (std::numbers::pi / 2))));
  const double step = delta / k;
  const double w1 = std::cos(step / 2);
  const double th =
      std::abs(std::abs(step) - std::numbers::pi / 2) <= 4 * std::numeric_limits<double>::epsilon()
          ? (step > 0 ? 1.0 : -1.0)
          : std::tan(step / 2);
  const auto on = [&](double t, double scale, double& x, double& y) {
    double c = 0, s = 0;
    exact_cos_sin(t, c, s);
    const double ex = rx * c * scale, ey = ry * s * scale;
    x = cx + cp * ex - sp * ey;
    y = cy + sp * ex + cp * ey;
  };
  double px = x1, py = y1;
  for (int i = 0; i < k; ++i) {
    const double a = theta1 + i * step, b = a + step;
    double mx = 0, my = 0, qx = 0, qy = 0;
    // The middle control point, where the end tangents meet: P0 + tan(step / 2) P0' on the
    // unit circle (tan(pi/4) is taken as 1 exactly, so quarter arcs of axis-aligned circles
    // have exact control points).
    double ca = 0, sa = 0;
    exact_cos_sin(a, ca, sa);
    const double ux0 = ca - th * sa, uy0 = sa + th * ca;
    mx = cx + cp * rx * ux0 - sp * ry * uy0;
    my = cy + sp * rx * ux0 + cp * ry * uy0;
    if (i + 1 == k) {
      qx = x2;
      qy = y2;
    } else {
      on(b, 1, qx, qy);
    }
    out.push_back({2, {px, py, mx, my, qx, qy}, {1, w1, 1}});
    px = qx;
    py = qy;
  }
}

class path_parser {
 public:
  explicit path_parser(std::string_view d) : d_(d) {}

  std::vector<exchange_curve> parse() {
    char cmd = 0;
    while (true) {
      skip_space();
      if (i_ >= d_.size()) break;
      const char c = d_[i_];
      if (std::isalpha(static_cast<unsigned char>(c))) {
        if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(c) == std::string_view::npos)
          fail(cat("unknown command '", std::string(1, c), "'"));
        if (cmd == 0 && c != 'M' && c != 'm') fail("path data must start with M or m");
        cmd = c;
        ++i_;
        command(cmd, true);
        if (cmd == 'M') cmd = 'L';
        if (cmd == 'm') cmd = 'l';
      } else {
        if (cmd == 0) fail("path data must start with M or m");
        if (cmd == 'Z' || cmd == 'z') fail("a number after Z (closepath takes none)");
        command(cmd, false);
      }
    }
    finish_subpath(false);
    return std::move(curves_);
  }

 private:
  std::string_view d_;
  std::size_t i_ = 0;
  double x_ = 0, y_ = 0, sx_ = 0, sy_ = 0;  // current point, subpath start
  double cx_ = 0, cy_ = 0;                  // last control point (for S and T)
  char last_ = 0;                           // previous command, upper case
  std::vector<piece> pieces_;
  std::vector<exchange_curve> curves_;

  [[noreturn]] void fail(const std::string& what) const {
    throw invalid_input(cat("SVG path: column ", i_ + 1, ": ", what));
  }
  void skip_space() {
    while (i_ < d_.size() &&
           (d_[i_] == ' ' || d_[i_] == '\t' || d_[i_] == '\n' || d_[i_] == '\r' || d_[i_] == '\f'))
      ++i_;
  }
  void skip_separator() {
    skip_space();
    if (i_ < d_.size() && d_[i_] == ',') {
      ++i_;
      skip_space();
    }
  }
  double number(char cmd) {
    skip_separator();
    const std::size_t b = i_;
    if (i_ < d_.size() && (d_[i_] == '+' || d_[i_] == '-')) ++i_;
    std::size_t digits = 0;
    while (i_ < d_.size() && std::isdigit(static_cast<unsigned char>(d_[i_]))) ++i_, ++digits;
    if (i_ < d_.size() && d_[i_] == '.') {
      ++i_;
      while (i_ < d_.size() && std::isdigit(static_cast<unsigned char>(d_[i_]))) ++i_, ++digits;
    }
    if (digits == 0) {
      i_ = b;
      fail(cat("command '", std::string(1, cmd), "' expects a number"));
    }
    if (i_ < d_.size() && (d_[i_] == 'e' || d_[i_] == 'E')) {
      std::size_t j = i_ + 1;
      if (j < d_.size() && (d_[j] == '+' || d_[j] == '-')) ++j;
      if (j < d_.size() && std::isdigit(static_cast<unsigned char>(d_[j]))) {
        while (j < d_.size() && std::isdigit(static_cast<unsigned char>(d_[j]))) ++j;
        i_ = j;
      }
    }
    std::string t(d_.substr(b, i_ - b));
    if (t.front() == '+') t.erase(0, 1);
    if (t.front() == '.' || (t.size() > 1 && t[0] == '-' && t[1] == '.'))
      t.insert(t.front() == '-' ? 1 : 0, "0");
    if (t.back() == '.') t += '0';
    const auto e = t.find_first_of("eE");
    if (e != std::string::npos && t[e - 1] == '.') t.insert(e, "0");
    const auto v = exchange::parse_real(t);
    if (!v) {
      i_ = b;
      fail(cat("number '", d_.substr(b, t.size()), "' is not finite"));
    }
    return *v;
  }
  bool flag(char cmd) {
    skip_separator();
    if (i_ < d_.size() && (d_[i_] == '0' || d_[i_] == '1')) return d_[i_++] == '1';
    fail(cat("command '", std::string(1, cmd), "' expects a flag 0 or 1"));
  }

  void finish_subpath(bool closed) {
    if (!pieces_.empty()) curves_.push_back(assemble(std::move(pieces_), closed));
    pieces_.clear();
  }
  void line_to(double x, double y) {
    pieces_.push_back({1, {x_, y_, x, y}, {1, 1}});
    x_ = x;
    y_ = y;
  }

  void command(char cmd, bool first) {
    const std::size_t before = pieces_.size(), at = i_;
    step(cmd, first);
    for (std::size_t k = before; k < pieces_.size(); ++k)
      for (const double v : pieces_[k].p)
        if (!std::isfinite(v)) {
          i_ = at;
          fail(cat("command '", std::string(1, cmd), "' gives a point with a coordinate beyond ",
                   "the double range (", v, "); the path's coordinates are too large"));
        }
  }
  void step(char cmd, bool first) {
    const bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    const double ox = rel ? x_ : 0, oy = rel ? y_ : 0;
    (void)first;
    switch (up) {
      case 'M': {
        const double x = number(cmd) + ox, y = number(cmd) + oy;
        finish_subpath(false);
        x_ = sx_ = x;
        y_ = sy_ = y;
        break;
      }
      case 'L': {
        const double x = number(cmd) + ox, y = number(cmd) + oy;
        line_to(x, y);
        break;
      }
      case 'H':
        line_to(number(cmd) + ox, y_);
        break;
      case 'V':
        line_to(x_, number(cmd) + oy);
        break;
      case 'C':
      case 'S': {
        double x1 = 0, y1 = 0;
        if (up == 'C') {
          x1 = number(cmd) + ox;
          y1 = number(cmd) + oy;
        } else if (last_ == 'C' || last_ == 'S') {
          x1 = 2 * x_ - cx_;
          y1 = 2 * y_ - cy_;
        } else {
          x1 = x_;
          y1 = y_;
        }
        const double x2 = number(cmd) + ox, y2 = number(cmd) + oy;
        const double x = number(cmd) + ox, y = number(cmd) + oy;
        pieces_.push_back({3, {x_, y_, x1, y1, x2, y2, x, y}, {1, 1, 1, 1}});
        cx_ = x2;
        cy_ = y2;
        x_ = x;
        y_ = y;
        break;
      }
      case 'Q':
      case 'T': {
        double x1 = 0, y1 = 0;
        if (up == 'Q') {
          x1 = number(cmd) + ox;
          y1 = number(cmd) + oy;
        } else if (last_ == 'Q' || last_ == 'T') {
          x1 = 2 * x_ - cx_;
          y1 = 2 * y_ - cy_;
        } else {
          x1 = x_;
          y1 = y_;
        }
        const double x = number(cmd) + ox, y = number(cmd) + oy;
        pieces_.push_back({2, {x_, y_, x1, y1, x, y}, {1, 1, 1}});
        cx_ = x1;
        cy_ = y1;
        x_ = x;
        y_ = y;
        break;
      }
      case 'A': {
        const double rx = number(cmd), ry = number(cmd), phi = number(cmd);
        const bool large = flag(cmd), sweep = flag(cmd);
        const double x = number(cmd) + ox, y = number(cmd) + oy;
        arc(pieces_, x_, y_, rx, ry, phi, large, sweep, x, y);
        x_ = x;
        y_ = y;
        break;
      }
      case 'Z': {
        if (x_ != sx_ || y_ != sy_) line_to(sx_, sy_);
        finish_subpath(true);
        x_ = sx_;
        y_ = sy_;
        break;
      }
      default:
        fail("unknown command");
    }
    last_ = up;
  }
};

/// The value of attribute `name` in the tag text `tag` (between '<' and '>'), if any.
inline bool attribute(std::string_view tag, std::string_view name, std::string& out) {
  std::size_t i = 0;
  while ((i = tag.find(name, i)) != std::string_view::npos) {
    const bool start_ok = i > 0 && (tag[i - 1] == ' ' || tag[i - 1] == '\t' || tag[i - 1] == '\n' ||
                                    tag[i - 1] == '\r');
    std::size_t j = i + name.size();
    while (j < tag.size() && (tag[j] == ' ' || tag[j] == '\t' || tag[j] == '\n')) ++j;
    if (start_ok && j < tag.size() && tag[j] == '=') {
      ++j;
      while (j < tag.size() && (tag[j] == ' ' || tag[j] == '\t' || tag[j] == '\n')) ++j;
      if (j < tag.size() && (tag[j] == '"' || tag[j] == '\'')) {
        const std::size_t e = tag.find(tag[j], j + 1);
        if (e == std::string_view::npos) return false;
        out = std::string(tag.substr(j + 1, e - j - 1));
        return true;
      }
    }
    i += name.size();
  }
  return false;
}

}  // namespace detail::svg

inline std::vector<exchange_curve> read_svg_path(std::string_view d) {
  return detail::svg::path_parser(d).parse();
}

inline std::vector<exchange_curve> read_svg(std::string_view text) {
  using detail::cat;
  std::vector<exchange_curve> out;
  std::size_t i = 0, paths = 0;
  while ((i = text.find('<', i)) != std::string_view::npos) {
    if (text.substr(i, 4) == "<!--") {
      const std::size_t e = text.find("-->", i + 4);
      if (e == std::string_view::npos) throw invalid_input("SVG: unterminated comment");
      i = e + 3;
      continue;
    }
    const std::size_t e = text.find('>', i);
    if (e == std::string_view::npos) throw invalid_input("SVG: unterminated tag");
    const std::string_view tag = text.substr(i, e - i);
    std::size_t line = 1 + static_cast<std::size_t>(std::count(
                               text.begin(), text.begin() + static_cast<std::ptrdiff_t>(i), '\n'));
    std::string value;
    if (detail::svg::attribute(tag, "transform", value))
      throw invalid_input(
          cat("SVG: line ", line, ": transform attributes are not supported ('", value, "')"));
    const bool is_path =
        tag.substr(0, 5) == "<path" &&
        (tag.size() == 5 || std::isspace(static_cast<unsigned char>(tag[5])) || tag[5] == '/');
    if (is_path) {
      ++paths;
      if (!detail::svg::attribute(tag, "d", value))
        throw invalid_input(cat("SVG: line ", line, ": <path> without a d attribute"));
      try {
        auto curves = read_svg_path(value);
        for (auto& c : curves) out.push_back(std::move(c));
      } catch (const invalid_input& err) {
        throw invalid_input(cat("SVG: line ", line, ": ", err.what()));
      }
    }
    i = e + 1;
  }
  if (paths == 0) throw invalid_input("SVG: the file has no <path> element");
  if (out.empty()) throw invalid_input("SVG: the paths draw nothing (no segments)");
  return out;
}

}  // namespace splinekit
