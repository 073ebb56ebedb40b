// SPDX-License-Identifier: MIT
#pragma once
// Random knot vectors for the surface tests (surface_test.cpp, surface_ops_test.cpp).
#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

namespace splinekit_test {

// Random non-decreasing clamped knots of degree p for n control points on [a, b], with some
// interior knots repeated (up to multiplicity p).
std::vector<double> random_knots(std::mt19937& g, std::size_t n, int p, double a, double b) {
  std::uniform_real_distribution<double> U(a, b);
  std::vector<double> inner;
  while (inner.size() < n - static_cast<std::size_t>(p) - 1) {
    const double t = U(g);
    const std::size_t rep = std::min<std::size_t>(
        1 + g() % static_cast<unsigned>(p), n - static_cast<std::size_t>(p) - 1 - inner.size());
    for (std::size_t r = 0; r < rep; ++r) inner.push_back(t);
  }
  std::sort(inner.begin(), inner.end());
  std::vector<double> t(static_cast<std::size_t>(p) + 1, a);
  t.insert(t.end(), inner.begin(), inner.end());
  t.insert(t.end(), static_cast<std::size_t>(p) + 1, b);
  return t;
}

}  // namespace splinekit_test
