// SPDX-License-Identifier: MIT
#pragma once
// Random exchange records for the exchange tests (tests/unit/exchange_test.cpp and the
// independent readers' test tests/exchange/occt_test.cpp): degrees 1..5, 2-D and 3-D,
// rational and not, non-uniform clamped knots, far from the origin and badly scaled.

#include <algorithm>
#include <cstddef>
#include <random>
#include <splinekit/exchange.hpp>
#include <vector>

namespace splinekit_test {

using splinekit::exchange_curve;

/// A random curve: degree 1..5, n in [p+1, p+9], non-uniform clamped knots with an interior
/// double knot sometimes, coordinates offset by `offset` and scaled by `scale`.
inline exchange_curve random_curve(std::mt19937& g, std::size_t dim, bool rational, double offset,
                                   double scale) {
  std::uniform_int_distribution<int> deg(1, 5), extra(0, 8);
  std::uniform_real_distribution<double> u01(0, 1);
  exchange_curve c;
  c.degree = deg(g);
  c.dim = dim;
  const std::size_t p = static_cast<std::size_t>(c.degree);
  const std::size_t n = p + 1 + static_cast<std::size_t>(extra(g));
  // Knots on their own scale (a far-off start, spans of 1e-3..1e3) so that distinct knots
  // stay distinct in double.
  const double knot_scales[] = {1, 1e-3, 1e3};
  const double a = (offset == 0 ? 0 : 1e6) * u01(g);
  const double span = knot_scales[g() % 3] * (0.5 + u01(g));
  std::vector<double> interior;
  for (std::size_t i = 0; i + p + 1 < n; ++i) interior.push_back(a + span * u01(g));
  std::sort(interior.begin(), interior.end());
  if (interior.size() >= 2 && p >= 2 && u01(g) < 0.3) interior[1] = interior[0];  // a double knot
  c.knots.assign(p + 1, a);
  c.knots.insert(c.knots.end(), interior.begin(), interior.end());
  c.knots.insert(c.knots.end(), p + 1, a + span);
  for (std::size_t i = 0; i < n * dim; ++i)
    c.control_points.push_back(offset + scale * (u01(g) - 0.5));
  if (rational)
    for (std::size_t i = 0; i < n; ++i) c.weights.push_back(0.2 + 3 * u01(g));
  c.closed = u01(g) < 0.2;
  return c;
}

/// `count` curves, cycling through dimension 2/3, polynomial/rational, offsets 0, 1e6, -3e7
/// and scales 1, 1e-8, 1e8, 3.7 (`cad_sizes`: 1, 1e3, 1e2, 3.7 instead, for readers that drop
/// curves below their length tolerance, as OpenCASCADE drops those shorter than 1e-7).
inline std::vector<exchange_curve> random_curves(unsigned seed, std::size_t count,
                                                 bool cad_sizes = false) {
  std::mt19937 g(seed);
  std::vector<exchange_curve> out;
  const double offsets[] = {0, 1e6, -3e7};
  const double scales[] = {1, cad_sizes ? 1e3 : 1e-8, cad_sizes ? 1e2 : 1e8, 3.7};
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(random_curve(g, 2 + i % 2, (i / 2) % 2 == 1, offsets[i % 3], scales[i % 4]));
  return out;
}

/// A 2-D record as STEP writes it: z = 0.
inline exchange_curve lifted(exchange_curve c) {
  if (c.dim != 2) return c;
  std::vector<double> xyz;
  for (std::size_t i = 0; i < c.control_points.size(); i += 2)
    xyz.insert(xyz.end(), {c.control_points[i], c.control_points[i + 1], 0.0});
  c.control_points = xyz;
  c.dim = 3;
  return c;
}

}  // namespace splinekit_test
