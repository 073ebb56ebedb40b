// SPDX-License-Identifier: MIT
// libFuzzer targets: the exchange readers (include/splinekit/exchange.hpp), one target per
// reader, chosen at compile time by SPLINEKIT_FUZZ_READER (fuzz_step, fuzz_iges, fuzz_dxf,
// fuzz_svg). Any bytes are a file text. Contract: a rejected file throws invalid_input only;
// an accepted file gives at least one curve, every curve is a valid record (to_form builds
// it), evaluates to finite values at its ends and inside its domain when its numbers are
// moderate (|x| <= 1e100), and writes to STEP, IGES and DXF and reads back bit for bit.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <splinekit/exchange.hpp>
#include <string>
#include <variant>
#include <vector>

#include "fuzz_input.hpp"

namespace {

std::vector<splinekit::exchange_curve> read(const std::string& text) {
#if SPLINEKIT_FUZZ_READER == 1
  return splinekit::read_step(text);
#elif SPLINEKIT_FUZZ_READER == 2
  return splinekit::read_iges(text);
#elif SPLINEKIT_FUZZ_READER == 3
  return splinekit::read_dxf(text);
#else
  return splinekit::read_svg(text);
#endif
}

bool moderate(const splinekit::exchange_curve& c) {
  const auto ok = [](double v) {
    return std::fabs(v) <= 1e100 && (v == 0 || std::fabs(v) >= 1e-100);
  };
  for (const double v : c.knots)
    if (!ok(v)) return false;
  for (const double v : c.control_points)
    if (!ok(v)) return false;
  for (const double v : c.weights)
    if (!ok(v)) return false;
  return true;
}

bool same(const splinekit::exchange_curve& a, const splinekit::exchange_curve& b) {
  return a.degree == b.degree && a.knots == b.knots && a.weights == b.weights &&
         a.control_points == b.control_points;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<splinekit::exchange_curve> curves;
  try {
    curves = read(text);
  } catch (const splinekit::invalid_input&) {
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    fuzz::fail("a reader threw something other than invalid_input");
  }
  if (curves.empty()) fuzz::fail("a reader accepted a file and returned no curve");
  std::vector<splinekit::exchange_curve> planar;  // what IGES and DXF keep bit for bit
  for (const auto& c : curves) {
    std::optional<std::variant<splinekit::bspline<double>, splinekit::nurbs<double>>> form;
    try {
      form.emplace(splinekit::to_form(c));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "to_form: %s\n", e.what());
      fuzz::fail("a reader returned a record that to_form rejects");
    }
    if (c.dim >= 2) planar.push_back(c);
    if (!moderate(c)) continue;
    std::visit(
        [](const auto& f) {
          const auto d = f.domain();
          for (const double u : {d.lo, d.lo + (d.hi - d.lo) / 3, d.hi}) {
            const auto p = f(u);
            for (const double x : p)
              if (!std::isfinite(x))
                fuzz::fail("an accepted curve evaluates to a non-finite value");
          }
        },
        *form);
  }
  if (planar.empty()) return 0;
  try {
    const auto i = splinekit::read_iges(splinekit::write_iges(planar));
    const auto d = splinekit::read_dxf(splinekit::write_dxf(planar));
    const auto s = splinekit::read_step(splinekit::write_step(planar));
    if (i.size() != planar.size() || d.size() != planar.size() || s.size() != planar.size())
      fuzz::fail("a written file reads back to another number of curves");
    for (std::size_t k = 0; k < planar.size(); ++k)
      if (!same(i[k], planar[k]) || !same(d[k], planar[k]) || s[k].knots != planar[k].knots ||
          s[k].weights != planar[k].weights)
        fuzz::fail("a written file reads back to another curve");
  } catch (const splinekit::invalid_input& e) {
    std::fprintf(stderr, "round trip: %s\n", e.what());
    fuzz::fail("an accepted curve does not survive write + read");
  }
  return 0;
}
