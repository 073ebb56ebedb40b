// SPDX-License-Identifier: MIT
// Shared inputs of the cubic_spline construction tests (cubic_stream_test, cubic_lanes_test).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <splinekit/cubic_spline.hpp>
#include <vector>

namespace cubic_test {

template <class Real>
struct data {
  std::vector<Real> x, y;
};

// Deterministic pseudo-random data (splitmix64): non-uniform abscissas from -1 with steps
// 0.1..1.1 (`wild`: 2^-6..2^6, twelve binades), ordinates in [-2, 2).
template <class Real = double>
data<Real> make_data(std::size_t points, std::size_t cols, std::uint64_t seed, bool wild = false) {
  std::uint64_t st = seed;
  auto next = [&] {
    std::uint64_t z = (st += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  data<Real> d;
  d.x.resize(points);
  double xv = -1.0;
  d.x[0] = static_cast<Real>(xv);
  for (std::size_t i = 1; i < points; ++i) {
    xv = wild ? xv + std::exp2(12.0 * next() - 6.0) : xv + 0.1 + next();
    d.x[i] = static_cast<Real>(xv);
  }
  d.y.resize(points * cols);
  for (Real& v : d.y) v = static_cast<Real>(4.0 * next() - 2.0);
  return d;
}

// One of each end condition, with values per column.
inline std::vector<splinekit::cubic_end<double>> ends(std::size_t cols) {
  using end = splinekit::cubic_end<double>;
  std::vector<double> v(cols), w(cols);
  for (std::size_t c = 0; c < cols; ++c) {
    v[c] = 0.75 - static_cast<double>(c);
    w[c] = -1.5 + 0.25 * static_cast<double>(c);
  }
  return {end::not_a_knot(), end::natural(), end::first_derivative(v), end::first_derivative(),
          end::second_derivative(w)};
}

}  // namespace cubic_test
