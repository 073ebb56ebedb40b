// SPDX-License-Identifier: MIT
#pragma once
// Seeded uniform random values for the unit tests (the same seed gives the same values).
#include <cstddef>
#include <random>
#include <vector>

namespace splinekit_test {

template <class Real>
std::vector<Real> random_values(std::size_t n, unsigned seed, Real lo, Real hi) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<Real> d(lo, hi);
  std::vector<Real> v(n);
  for (auto& x : v) x = d(g);
  return v;
}

}  // namespace splinekit_test
