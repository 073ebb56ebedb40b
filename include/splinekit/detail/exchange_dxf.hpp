// SPDX-License-Identifier: MIT
#pragma once
// DXF curves: SPLINE entities (group codes 70 flags, 71 degree, 72 knot count, 73 control
// point count, 74 fit point count, 40 knots, 41 weights, 10/20/30 control points) in a
// minimal R2000 file, and the reader of the ENTITIES section's SPLINEs.

#include <cstddef>
#include <cstdio>
#include <splinekit/detail/exchange_common.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace splinekit {
namespace detail::dxf {

using detail::cat;

struct group {
  int code = 0;
  std::string value;
  std::size_t line = 0;  ///< line of the group code (1-based)
};

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

inline std::vector<group> groups(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t e = text.find('\n', i);
    if (e == std::string_view::npos) e = text.size();
    lines.push_back(text.substr(i, e - i));
    i = e + 1;
  }
  if (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  if (lines.size() % 2 != 0)
    throw invalid_input(cat("DXF: line ", lines.size(), ": a group code without a value"));
  std::vector<group> out;
  for (std::size_t k = 0; k < lines.size(); k += 2) {
    const auto code = exchange::parse_integer(trim(lines[k]));
    if (!code || *code < 0 || *code > 1071)
      throw invalid_input(
          cat("DXF: line ", k + 1, ": group code '", trim(lines[k]), "' is not 0..1071"));
    std::string_view v = lines[k + 1];
    if (!v.empty() && v.back() == '\r') v.remove_suffix(1);
    out.push_back({static_cast<int>(*code), std::string(trim(v)), k + 1});
  }
  return out;
}

inline double number(const group& g) {
  const auto v = exchange::parse_real(g.value);
  if (!v)
    throw invalid_input(cat("DXF: line ", g.line + 1, ": group ", g.code, " value '", g.value,
                            "' is not a finite number"));
  return *v;
}

inline long long integer(const group& g) {
  const auto v = exchange::parse_integer(g.value);
  if (!v || *v < -1000000000 || *v > 1000000000)
    throw invalid_input(cat("DXF: line ", g.line + 1, ": group ", g.code, " value '", g.value,
                            "' is not an integer"));
  return *v;
}

inline exchange_curve spline(const std::vector<group>& g, std::size_t b, std::size_t e) {
  const std::string where = cat("DXF: SPLINE at line ", g[b].line);
  long long flags = 0, degree = -1, nk = -1, nc = -1, nf = 0;
  exchange_curve c;
  std::vector<double> w;
  std::size_t coord = 0;
  for (std::size_t k = b + 1; k < e; ++k) {
    const group& x = g[k];
    switch (x.code) {
      case 8:
        c.name = x.value;
        break;
      case 70:
        flags = integer(x);
        break;
      case 71:
        degree = integer(x);
        break;
      case 72:
        nk = integer(x);
        break;
      case 73:
        nc = integer(x);
        break;
      case 74:
        nf = integer(x);
        break;
      case 40:
        c.knots.push_back(number(x));
        break;
      case 41:
        w.push_back(number(x));
        break;
      case 10:
        c.control_points.push_back(number(x));
        c.control_points.push_back(0);
        c.control_points.push_back(0);
        coord = 1;
        break;
      case 20:
      case 30:
        if (coord != static_cast<std::size_t>(x.code / 10 - 1))
          throw invalid_input(cat(where, ": line ", x.line, ": group ", x.code,
                                  " out of order (expected after ", x.code - 10, ")"));
        c.control_points[c.control_points.size() - 3 + coord] = number(x);
        coord = x.code == 20 ? 2 : 0;
        break;
      default:
        break;
    }
  }
  if (degree < 1 || degree > 64)
    throw invalid_input(cat(where, ": degree (group 71) = ", degree, " is not in 1..64"));
  c.degree = static_cast<int>(degree);
  c.dim = 3;
  c.closed = (flags & 3) != 0;
  if (nc == 0 && nf > 0)
    throw invalid_input(cat(where, ": a spline given only by ", nf,
                            " fit points is not supported (no control points)"));
  const std::size_t n = c.control_points.size() / 3;
  if (nk != static_cast<long long>(c.knots.size()))
    throw invalid_input(
        cat(where, ": group 72 says ", nk, " knots, the entity has ", c.knots.size()));
  if (nc != static_cast<long long>(n))
    throw invalid_input(cat(where, ": group 73 says ", nc, " control points, the entity has ", n));
  if (!w.empty()) {
    if (w.size() != n)
      throw invalid_input(
          cat(where, ": ", w.size(), " weights (group 41) for ", n, " control points"));
    c.weights = std::move(w);
  }
  validate_exchange_curve(c, where);
  if ((flags & 8) != 0) exchange::drop_zero_z(c);
  return c;
}

}  // namespace detail::dxf

inline std::vector<exchange_curve> read_dxf(std::string_view text) {
  using detail::cat;
  using detail::dxf::group;
  const std::vector<group> g = detail::dxf::groups(text);
  std::vector<exchange_curve> out;
  std::vector<std::string> unsupported;
  bool entities = false, eof = false;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (g[k].code != 0) continue;
    if (g[k].value == "EOF") {
      eof = true;
      break;
    }
    if (g[k].value != "SECTION") continue;
    if (k + 1 >= g.size() || g[k + 1].code != 2)
      throw invalid_input(cat("DXF: line ", g[k].line, ": SECTION without a name (group 2)"));
    if (g[k + 1].value != "ENTITIES") continue;
    entities = true;
    std::size_t i = k + 2;
    bool closed = false;
    while (i < g.size()) {
      if (g[i].code != 0)
        throw invalid_input(cat("DXF: line ", g[i].line, ": expected an entity (group 0)"));
      if (g[i].value == "ENDSEC") {
        closed = true;
        break;
      }
      std::size_t e = i + 1;
      while (e < g.size() && g[e].code != 0) ++e;
      if (g[i].value == "SPLINE") {
        out.push_back(detail::dxf::spline(g, i, e));
      } else {
        unsupported.push_back(g[i].value);
      }
      i = e;
    }
    if (!closed) throw invalid_input("DXF: the ENTITIES section has no ENDSEC");
    k = i;
  }
  if (!entities) throw invalid_input("DXF: the file has no ENTITIES section");
  if (!eof) throw invalid_input("DXF: the file does not end with 0/EOF");
  if (!unsupported.empty())
    throw invalid_input(cat("DXF: unsupported entities (only SPLINE is read): ",
                            detail::exchange::name_list(unsupported)));
  if (out.empty()) throw invalid_input("DXF: the ENTITIES section has no SPLINE");
  return out;
}

inline std::string write_dxf(std::span<const exchange_curve> curves) {
  using detail::cat;
  using detail::exchange::coord;
  if (curves.empty()) throw invalid_input("write_dxf: no curves to write");
  for (std::size_t i = 0; i < curves.size(); ++i)
    detail::exchange::validate_for_writing(curves[i], "write_dxf", i);
  std::string out;
  const auto put = [&](int code, const std::string& v) {
    std::string c = std::to_string(code);
    out += std::string(3 - std::min<std::size_t>(3, c.size()), ' ') + c + "\n" + v + "\n";
  };
  const auto num = [](double v) { return cat(v); };
  put(0, "SECTION");
  put(2, "HEADER");
  put(9, "$ACADVER");
  put(1, "AC1015");
  put(9, "$HANDSEED");
  put(5, "FFFF");
  put(0, "ENDSEC");
  put(0, "SECTION");
  put(2, "ENTITIES");
  unsigned handle = 0x100;
  for (const auto& c : curves) {
    put(0, "SPLINE");
    char hex[16];
    std::snprintf(hex, sizeof hex, "%X", handle++);
    put(5, hex);
    put(100, "AcDbEntity");
    std::string layer;
    for (const char ch : c.name)
      layer += (ch > 0x20 && ch < 0x7F && ch != '<' && ch != '>' && ch != '/' && ch != '\\' &&
                ch != '"' && ch != ':' && ch != ';' && ch != '?' && ch != '*' && ch != '|' &&
                ch != '=' && ch != '`')
                   ? ch
                   : '_';
    put(8, layer.empty() ? "0" : layer);
    put(100, "AcDbSpline");
    const bool planar = c.dim == 2;
    if (planar) {
      put(210, "0.0");
      put(220, "0.0");
      put(230, "1.0");
    }
    put(70, cat((c.closed ? 1 : 0) + (c.rational() ? 4 : 0) + (planar ? 8 : 0)));
    put(71, cat(c.degree));
    put(72, cat(c.knots.size()));
    put(73, cat(c.size()));
    put(74, "0");
    put(42, "1e-10");
    put(43, "1e-10");
    for (const double k : c.knots) put(40, num(k));
    if (c.rational())
      for (const double w : c.weights) put(41, num(w));
    for (std::size_t i = 0; i < c.size(); ++i) {
      put(10, num(coord(c, i, 0)));
      put(20, num(coord(c, i, 1)));
      put(30, num(coord(c, i, 2)));
    }
  }
  put(0, "ENDSEC");
  put(0, "EOF");
  return out;
}

}  // namespace splinekit
