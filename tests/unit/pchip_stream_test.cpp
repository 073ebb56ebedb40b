// SPDX-License-Identifier: MIT
// PCHIP's one-column streaming pass (detail/monotone.hpp) against the general path of
// monotone.hpp (taken for two columns): the same breakpoints, coefficients and end
// expansion bit for bit, on random data with flat runs, sign changes and extrema, abscissas
// far from the origin (1e6) and badly scaled (1e-8 .. 1e8), lengths on either side of the
// pass's blocks of 512 segments; and K8's underflow still reported from the one-column call.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <splinekit/monotone.hpp>
#include <string>
#include <vector>

namespace {

template <class T>
class pchip_stream_test : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(pchip_stream_test, reals);

TYPED_TEST(pchip_stream_test, SameBitsAsTheGeneralPath) {
  using T = TypeParam;
  std::mt19937 gen(13);
  std::uniform_real_distribution<double> step(0.1, 2.0), val(-1.0, 1.0), coin(0.0, 1.0);
  for (const std::size_t np : {3u, 4u, 7u, 100u, 512u, 513u, 514u, 1025u, 3000u})
    for (const double offset : {0.0, 1e6})
      for (const double scale : {1e-8, 1.0, 1e8}) {
        if (std::is_same_v<T, float> && offset != 0.0 && scale < 1e-2) continue;  // resolution
        std::vector<T> x(np), y(np), y2(2 * np);
        double c = 0, v = 0;
        for (std::size_t i = 0; i < np; ++i) {
          c += step(gen);
          x[i] = static_cast<T>(offset + scale * c);
          const double r = coin(gen);
          v = r < 0.2 ? v : (r < 0.6 ? v + val(gen) : val(gen));  // flat runs, steps, noise
          y[i] = static_cast<T>(v * 1e3);
          y2[2 * i] = y2[2 * i + 1] = y[i];
        }
        const std::string what = "np " + std::to_string(np) + " offset " + std::to_string(offset) +
                                 " scale " + std::to_string(scale);
        const auto one = splinekit::pchip(std::span<const T>(x), std::span<const T>(y), 1);
        const auto two = splinekit::pchip(std::span<const T>(x), std::span<const T>(y2), 2);
        const auto b1 = one.breakpoints(), b2 = two.breakpoints();
        ASSERT_EQ(b1.size(), b2.size()) << what;
        for (std::size_t i = 0; i < b1.size(); ++i) ASSERT_EQ(b1[i], b2[i]) << what;
        const auto c1 = one.coefficients(), c2 = two.coefficients();
        ASSERT_EQ(2 * c1.size(), c2.size()) << what;
        for (std::size_t k = 0; k + 1 < np; ++k)
          for (std::size_t j = 0; j < 4; ++j)
            ASSERT_EQ(c1[4 * k + j], c2[8 * k + 2 * j])
                << what << " segment " << k << " power " << j;
        // the end expansion (the last key exactly) and values at random points
        EXPECT_EQ(one(x.back())[0], y.back()) << what;
        std::uniform_real_distribution<double> at(static_cast<double>(x.front()),
                                                  static_cast<double>(x.back()));
        for (int r = 0; r < 20; ++r) {
          const T u = static_cast<T>(at(gen));
          ASSERT_EQ(one(u)[0], two(u)[0]) << what << " u " << u;
        }
      }
}

// K8 (docs/robustness.md): a segment so wide that its cubic coefficients underflow is
// reported from the one-column call too (the pass's flag sends it to the general path).
TEST(pchip_stream, UnderflowStillReported) {
  const std::vector<double> x{0.0, 1e110, 2e110, 3e110}, y{0.0, 1.0, 0.0, 1.0};
  EXPECT_THROW((void)splinekit::pchip(x, y), splinekit::numerical_error);
}

}  // namespace
