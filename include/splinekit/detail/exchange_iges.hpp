// SPDX-License-Identifier: MIT
#pragma once
// IGES 5.3 curves: entity 126 (rational B-spline curve) in fixed 80-column records — Start,
// Global (Hollerith strings, the delimiters it declares), Directory (two 8-column-field lines
// per entity, pointing at its parameter lines), Parameter (columns 1-64, the DE pointer in
// 65-72) and Terminate sections.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <optional>
#include <splinekit/detail/exchange_common.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace splinekit {
namespace detail::iges {

using detail::cat;

/// One fixed-width record: `data` (up to `width` characters) padded, then the section
/// letter and the sequence number in columns 73-80.
inline std::string record_line(std::string_view data, char section, std::size_t seq) {
  std::string line(data);
  line.resize(72, ' ');
  std::string num = std::to_string(seq);
  line += section;
  line += std::string(7 - std::min<std::size_t>(7, num.size()), ' ') + num;
  return line + "\n";
}

inline std::string right(std::string_view s, std::size_t w) {
  std::string out(s.substr(0, w));
  return std::string(w - out.size(), ' ') + out;
}

/// Packs tokens (each ending with its delimiter) into lines of at most `width` columns,
/// breaking only between tokens (a longer token is split).
inline std::vector<std::string> pack(const std::vector<std::string>& tokens, std::size_t width) {
  std::vector<std::string> lines(1);
  for (std::string t : tokens) {
    while (!t.empty()) {
      if (lines.back().size() + t.size() <= width) {
        lines.back() += t;
        t.clear();
      } else if (lines.back().empty()) {
        lines.back() = t.substr(0, width);
        t.erase(0, width);
        lines.emplace_back();
      } else {
        lines.emplace_back();
      }
    }
  }
  if (lines.back().empty() && lines.size() > 1) lines.pop_back();
  return lines;
}

inline std::string hollerith(std::string_view s) {
  std::string clean;
  for (const char c : s) clean += (c >= 0x20 && c < 0x7F) ? c : '_';
  return cat(clean.size(), "H", clean);
}

/// A parameter token of an IGES parameter or global section: a Hollerith string or a plain
/// field (number, empty = default).
struct token {
  std::string text;
  bool is_string = false;
};

/// Splits `s` at `pd` (parameter) and `rd` (record) delimiters, reading nHxxx strings whole.
/// Stops after the record delimiter; `where` names the section for messages.
inline std::vector<token> tokenize(std::string_view s, char pd, char rd, const std::string& where) {
  std::vector<token> out;
  std::size_t i = 0;
  while (true) {
    while (i < s.size() && s[i] == ' ') ++i;
    token t;
    const std::size_t b = i;
    std::size_t j = i;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    if (j > b && j < s.size() && s[j] == 'H') {
      const auto n = exchange::parse_integer(s.substr(b, j - b));
      if (!n || *n < 0 || static_cast<std::size_t>(*n) > s.size() - j - 1)
        throw invalid_input(cat(where, ": Hollerith string at column ", b + 1,
                                " runs past the end of the section"));
      t.text = std::string(s.substr(j + 1, static_cast<std::size_t>(*n)));
      t.is_string = true;
      i = j + 1 + static_cast<std::size_t>(*n);
      while (i < s.size() && s[i] == ' ') ++i;
    } else {
      while (i < s.size() && s[i] != pd && s[i] != rd) ++i;
      std::string_view f = s.substr(b, i - b);
      while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
      t.text = std::string(f);
    }
    out.push_back(std::move(t));
    if (i >= s.size())
      throw invalid_input(cat(where, ": no record delimiter '", std::string(1, rd), "'"));
    if (s[i] == rd) break;
    if (s[i] != pd)
      throw invalid_input(cat(where, ": expected a delimiter after the string at column ", b + 1));
    ++i;
  }
  return out;
}

struct line_t {
  std::string text;        // 80 columns
  std::size_t number = 0;  // line number in the file
};

struct dir_entry {
  int type = 0, form = 0;
  long long pointer = 0, count = 0, transform = 0;
  std::string label;
  std::size_t seq = 0;  // D sequence number of its first line
};

class reader {
 public:
  explicit reader(std::string_view text) { split(text); }

  std::vector<exchange_curve> read() {
    read_global();
    read_directory();
    std::vector<exchange_curve> out;
    std::vector<std::string> unsupported;
    for (const auto& e : dir_) {
      if (e.type == 126) continue;
      if (e.type == 0 || e.type == 124 || e.type == 314 || e.type == 402 || e.type == 406 ||
          e.type == 410)
        continue;
      unsupported.push_back(cat("entity ", e.type, " (D ", e.seq, ")"));
    }
    if (!unsupported.empty())
      throw invalid_input(cat("IGES: unsupported entities (only entity 126 is read): ",
                              exchange::name_list(unsupported)));
    for (const auto& e : dir_)
      if (e.type == 126) out.push_back(curve(e));
    if (out.empty()) throw invalid_input("IGES: the file has no entity 126 (B-spline curve)");
    return out;
  }

 private:
  std::vector<line_t> s_, g_, d_, p_;
  char pd_ = ',', rd_ = ';';
  std::vector<dir_entry> dir_;

  void split(std::string_view text) {
    std::size_t n = 0, i = 0;
    bool terminated = false;
    while (i < text.size()) {
      std::size_t e = text.find('\n', i);
      if (e == std::string_view::npos) e = text.size();
      std::string_view l = text.substr(i, e - i);
      i = e + 1;
      ++n;
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      if (l.empty() && i >= text.size()) break;
      if (terminated) {
        if (l.find_first_not_of(' ') == std::string_view::npos) continue;
        throw invalid_input(cat("IGES: line ", n, ": text after the T (terminate) record"));
      }
      if (l.size() > 80)
        throw invalid_input(cat("IGES: line ", n, ": ", l.size(), " columns (records have 80)"));
      if (l.size() < 73)
        throw invalid_input(
            cat("IGES: line ", n, ": ", l.size(), " columns, no section letter in column 73"));
      line_t line{std::string(l), n};
      line.text.resize(80, ' ');
      switch (l[72]) {
        case 'S':
          s_.push_back(std::move(line));
          break;
        case 'G':
          g_.push_back(std::move(line));
          break;
        case 'D':
          d_.push_back(std::move(line));
          break;
        case 'P':
          p_.push_back(std::move(line));
          break;
        case 'T':
          terminated = true;
          break;
        case 'C':
          throw invalid_input(cat("IGES: line ", n, ": compressed IGES is not supported"));
        default:
          throw invalid_input(cat("IGES: line ", n, ": section letter '", std::string(1, l[72]),
                                  "' in column 73 is not S, G, D, P or T"));
      }
    }
    if (!terminated) throw invalid_input("IGES: the file has no T (terminate) record");
    if (g_.empty()) throw invalid_input("IGES: the file has no G (global) section");
  }

  void read_global() {
    std::string g;
    for (const auto& l : g_) g += l.text.substr(0, 72);
    std::size_t i = 0;
    if (g.compare(0, 2, "1H") == 0 && g.size() > 3) {
      pd_ = g[2];
      i = 3;
    }
    if (i >= g.size() || g[i] != pd_)
      throw invalid_input("IGES: G record 1: the parameter delimiter is not followed by itself");
    ++i;
    if (g.compare(i, 2, "1H") == 0 && g.size() > i + 2) rd_ = g[i + 2];
    if (pd_ == rd_ || pd_ == ' ' || rd_ == ' ')
      throw invalid_input("IGES: G record 1: invalid parameter or record delimiter");
    (void)tokenize(g, pd_, rd_, "IGES: G section");  // well-formed (strings, a record end)
  }

  static long long field(const line_t& l, std::size_t k, const char* name) {
    std::string_view f = std::string_view(l.text).substr(k * 8, 8);
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    if (f.empty()) return 0;
    const auto v = exchange::parse_integer(f);
    if (!v)
      throw invalid_input(cat("IGES: line ", l.number, ": D field ", name, " (columns ", k * 8 + 1,
                              "-", k * 8 + 8, ") = '", f, "' is not an integer"));
    return *v;
  }

  void read_directory() {
    if (d_.size() % 2 != 0)
      throw invalid_input(cat("IGES: ", d_.size(), " D records (two per entity)"));
    for (std::size_t k = 0; k < d_.size(); k += 2) {
      dir_entry e;
      e.seq = k + 1;
      e.type = static_cast<int>(field(d_[k], 0, "entity type"));
      e.pointer = field(d_[k], 1, "parameter data");
      e.transform = field(d_[k], 6, "transformation matrix");
      const long long t2 = field(d_[k + 1], 0, "entity type");
      if (t2 != e.type)
        throw invalid_input(cat("IGES: D entry ", e.seq, ": entity type ", e.type,
                                " on its first line, ", t2, " on its second"));
      e.count = field(d_[k + 1], 3, "parameter line count");
      e.form = static_cast<int>(field(d_[k + 1], 4, "form"));
      std::string label = d_[k + 1].text.substr(56, 8);
      while (!label.empty() && label.back() == ' ') label.pop_back();
      while (!label.empty() && label.front() == ' ') label.erase(0, 1);
      e.label = label;
      dir_.push_back(e);
    }
  }

  std::vector<token> parameters(const dir_entry& e) const {
    if (e.pointer < 1 || e.count < 1 ||
        static_cast<std::size_t>(e.pointer + e.count - 1) > p_.size())
      throw invalid_input(cat("IGES: D entry ", e.seq, ": parameter lines ", e.pointer, "..",
                              e.pointer + e.count - 1, " lie outside the ", p_.size(),
                              " P records"));
    std::string data;
    for (long long k = e.pointer; k < e.pointer + e.count; ++k) {
      const line_t& l = p_[static_cast<std::size_t>(k - 1)];
      std::string_view back = std::string_view(l.text).substr(64, 8);
      while (!back.empty() && back.front() == ' ') back.remove_prefix(1);
      while (!back.empty() && back.back() == ' ') back.remove_suffix(1);
      const auto de = exchange::parse_integer(back);
      if (!de || *de != static_cast<long long>(e.seq))
        throw invalid_input(cat("IGES: P record ", k, " (line ", l.number, "): its DE pointer '",
                                back, "' is not ", e.seq));
      data += l.text.substr(0, 64);
    }
    return tokenize(data, pd_, rd_, cat("IGES: P record ", e.pointer));
  }

  exchange_curve curve(const dir_entry& e) const {
    const std::string where = cat("IGES: entity 126 (D ", e.seq, ", P record ", e.pointer, ")");
    if (e.transform != 0)
      throw invalid_input(cat(where, ": a transformation matrix (entity 124, D ", e.transform,
                              ") is not supported"));
    const auto tok = parameters(e);
    std::size_t at = 0;
    const auto next = [&](const char* what) -> const token& {
      if (at >= tok.size())
        throw invalid_input(cat(where, ": ", tok.size(), " parameters, missing ", what));
      return tok[at++];
    };
    const auto integer = [&](const char* what) {
      const token& t = next(what);
      const auto v = t.is_string ? std::nullopt : exchange::parse_integer(t.text);
      if (!v) throw invalid_input(cat(where, ": ", what, " = '", t.text, "' is not an integer"));
      return *v;
    };
    const auto real = [&](const std::string& what) {
      const token& t = next(what.c_str());
      const auto v = t.is_string ? std::nullopt : exchange::parse_real(t.text);
      if (!v)
        throw invalid_input(cat(where, ": ", what, " = '", t.text, "' is not a finite number"));
      return *v;
    };
    if (integer("the entity type") != 126)
      throw invalid_input(cat(where, ": the parameters do not start with 126"));
    const long long k = integer("K (upper index of the control points)");
    const long long m = integer("M (degree)");
    if (!(m >= 1 && m <= 64))
      throw invalid_input(cat(where, ": degree M = ", m, " is not in 1..64"));
    if (!(k >= m && k < 10000000))
      throw invalid_input(cat(where, ": K = ", k, " must be at least the degree M = ", m));
    const long long planar = integer("PROP1 (planar)");
    const long long closed = integer("PROP2 (closed)");
    const long long polynomial = integer("PROP3 (polynomial)");
    (void)integer("PROP4 (periodic)");
    exchange_curve c;
    c.degree = static_cast<int>(m);
    c.closed = closed == 1;
    c.dim = 3;
    c.name = e.label;
    const auto n = static_cast<std::size_t>(k + 1);
    for (std::size_t j = 0; j < n + static_cast<std::size_t>(m) + 1; ++j)
      c.knots.push_back(real(cat("knot T(", j, ")")));
    std::vector<double> w;
    for (std::size_t j = 0; j < n; ++j) w.push_back(real(cat("weight W(", j, ")")));
    for (std::size_t j = 0; j < 3 * n; ++j)
      c.control_points.push_back(real(cat("control point ", j / 3, " coordinate ", j % 3)));
    const double v0 = real("V(0)"), v1 = real("V(1)");
    double normal[3] = {0, 0, 0};
    bool has_normal = true;
    for (double& x : normal) {
      if (at >= tok.size()) {
        has_normal = false;
        break;
      }
      x = real("the normal");
    }
    const bool equal_weights =
        std::all_of(w.begin(), w.end(), [&](double x) { return x == w.front(); });
    if (!(polynomial == 1 && equal_weights)) c.weights = w;
    validate_exchange_curve(c, where);
    const double lo = c.knots[static_cast<std::size_t>(m)], hi = c.knots[n];
    const double tol = 1e-12 * std::max({std::abs(lo), std::abs(hi), hi - lo});
    if (!(std::abs(v0 - lo) <= tol && std::abs(v1 - hi) <= tol))
      throw invalid_input(cat(where, ": parameter range V = [", v0, ", ", v1,
                              "] is not the knot domain [", lo, ", ", hi,
                              "] (trimmed curves are not supported)"));
    if (planar == 1 && has_normal && normal[0] == 0 && normal[1] == 0 && normal[2] == 1)
      exchange::drop_zero_z(c);
    return c;
  }
};

}  // namespace detail::iges

inline std::vector<exchange_curve> read_iges(std::string_view text) {
  return detail::iges::reader(text).read();
}

inline std::string write_iges(std::span<const exchange_curve> curves, std::string_view file_name) {
  using detail::cat;
  using detail::exchange::real_text;
  using namespace detail::iges;
  if (curves.empty()) throw invalid_input("write_iges: no curves to write");
  double max_coord = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    detail::exchange::validate_for_writing(curves[i], "write_iges", i);
    for (const double x : curves[i].control_points) max_coord = std::max(max_coord, std::abs(x));
  }
  const auto r = [](double v) { return real_text(v, 'D'); };
  std::string out = record_line("splinekit: B-spline curves (IGES 5.3, entity 126)", 'S', 1);
  const std::vector<std::string> global = {"1H,,",
                                           "1H;,",
                                           hollerith("splinekit") + ",",
                                           hollerith(file_name) + ",",
                                           hollerith("splinekit") + ",",
                                           hollerith("splinekit") + ",",
                                           "32,",
                                           "308,",
                                           "15,",
                                           "308,",
                                           "15,",
                                           hollerith("splinekit") + ",",
                                           "1.0,",
                                           "2,",
                                           "2HMM,",
                                           "1,",
                                           "1.0,",
                                           "15H20000101.000000,",
                                           "1.0D-10,",
                                           r(max_coord) + ",",
                                           ",",
                                           ",",
                                           "11,",
                                           "0,",
                                           "15H20000101.000000;"};
  std::size_t gs = 0;
  for (const auto& l : pack(global, 72)) out += record_line(l, 'G', ++gs);
  // Parameter data first (the D entries need their pointers and line counts).
  std::string dsec, psec;
  std::size_t ps = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    const std::size_t de = 2 * i + 1;
    const std::size_t n = c.size();
    std::vector<std::string> t;
    t.push_back("126,");
    t.push_back(cat(n - 1, ","));
    t.push_back(cat(c.degree, ","));
    t.push_back(c.dim == 2 ? "1," : "0,");
    t.push_back(c.closed ? "1," : "0,");
    t.push_back(c.rational() ? "0," : "1,");
    t.push_back("0,");
    for (const double k : c.knots) t.push_back(r(k) + ",");
    for (std::size_t j = 0; j < n; ++j) t.push_back(r(c.rational() ? c.weights[j] : 1.0) + ",");
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t d = 0; d < 3; ++d) t.push_back(r(detail::exchange::coord(c, j, d)) + ",");
    const auto p = static_cast<std::size_t>(c.degree);
    t.push_back(r(c.knots[p]) + ",");
    t.push_back(r(c.knots[n]) + ",");
    t.push_back(c.dim == 2 ? "0.,0.,1.;" : "0.,0.,0.;");
    const auto lines = pack(t, 64);
    const std::size_t first = ps + 1;
    for (const auto& l : lines) {
      std::string data = l;
      data.resize(64, ' ');
      data += right(std::to_string(de), 8);
      psec += record_line(data, 'P', ++ps);
    }
    std::string label = c.name.substr(0, 8);
    for (char& ch : label)
      if (!(ch > 0x20 && ch < 0x7F)) ch = '_';
    dsec += record_line(
        cat(right("126", 8), right(std::to_string(first), 8), right("0", 8), right("0", 8),
            right("0", 8), right("0", 8), right("0", 8), right("0", 8), "00000000"),
        'D', de);
    dsec += record_line(
        cat(right("126", 8), right("0", 8), right("0", 8), right(std::to_string(lines.size()), 8),
            right("0", 8), std::string(16, ' '), right(label, 8), right("0", 8)),
        'D', de + 1);
  }
  out += dsec;
  out += psec;
  out += record_line(
      cat("S", right("1", 7), "G", right(std::to_string(gs), 7), "D",
          right(std::to_string(2 * curves.size()), 7), "P", right(std::to_string(ps), 7)),
      'T', 1);
  return out;
}

}  // namespace splinekit
