// SPDX-License-Identifier: MIT
// Compile checks: explicit instantiation of every core class template (and the basis
// function templates) for float, double, long double and splinekit::rational, so a template
// error in a member that no other test calls still fails the build; and a user's own point
// type, known to splinekit only through a point_traits specialisation, building a bspline
// and a bezier.

#include <gtest/gtest.h>

#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/rational.hpp>
#include <vector>

// --- explicit instantiations ------------------------------------------------------------------
#define SPLINEKIT_TEST_INSTANTIATE(T)                                                          \
  template class splinekit::knot_vector<T>;                                                    \
  template class splinekit::bspline<T>;                                                        \
  template class splinekit::bezier<T>;                                                         \
  template class splinekit::ppoly<T>;                                                          \
  template T splinekit::basis<T>(std::span<const T>, int, std::size_t, const T&);              \
  template void splinekit::basis_functions<T>(const splinekit::knot_vector<T>&, std::size_t,   \
                                              const T&, std::span<T>);                         \
  template void splinekit::basis_derivatives<T>(const splinekit::knot_vector<T>&, std::size_t, \
                                                const T&, int, std::span<T>);                  \
  template std::vector<splinekit::polynomial_piece<T>> splinekit::basis_polynomial<T>(         \
      std::span<const T>, int, std::size_t);

SPLINEKIT_TEST_INSTANTIATE(float)
SPLINEKIT_TEST_INSTANTIATE(double)
SPLINEKIT_TEST_INSTANTIATE(long double)
SPLINEKIT_TEST_INSTANTIATE(splinekit::rational)
#undef SPLINEKIT_TEST_INSTANTIATE
template class splinekit::nurbs<float>;
template class splinekit::nurbs<double>;
template class splinekit::nurbs<long double>;
// nurbs<rational> too: circle() is a constrained member template, so explicit instantiation
// skips it with every compiler (Clang 14 instantiated a constrained non-template member).
template class splinekit::nurbs<splinekit::rational>;

// --- an archetype user point type -------------------------------------------------------------
namespace user {
/// A point type splinekit has never heard of: private data, accessors only.
class vec3 {
 public:
  constexpr vec3(float x, float y, float z) : v_{x, y, z} {}
  [[nodiscard]] constexpr float at(std::size_t i) const { return v_[i]; }

 private:
  float v_[3];
};
}  // namespace user

template <>
struct splinekit::point_traits<user::vec3> {
  using scalar_type = float;
  static constexpr std::size_t dim = 3;
  static constexpr float get(const user::vec3& p, std::size_t i) { return p.at(i); }
};

static_assert(splinekit::point_like<user::vec3>);
static_assert(splinekit::point_range<std::vector<user::vec3>>);
static_assert(!splinekit::point_like<int>);

namespace {

TEST(compile_archetype, user_point_type_builds_a_bspline_and_a_bezier) {
  const std::vector<user::vec3> pts{{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 2}};
  // Converted once at the boundary: float coordinates into a double curve.
  const splinekit::bspline<double> c(splinekit::knot_vector<double>::clamped(4, 3), pts);
  EXPECT_EQ(c.dim(), 3U);
  EXPECT_EQ(c.size(), 4U);
  EXPECT_EQ(c(1.0), (std::vector<double>{4, 0, 2}));
  const splinekit::bezier<float> b(pts);
  EXPECT_EQ(b.degree(), 3);
  // Midpoint (P0 + 3 P1 + 3 P2 + P3) / 8 = (16, 12, 5) / 8: dyadic, exact in float.
  EXPECT_EQ(b(0.5f), (std::vector<float>{2, 1.5f, 0.625f}));
  EXPECT_EQ(to_bspline(b)(0.5f), b(0.5f));
}

TEST(compile_archetype, long_double_curve_evaluates) {
  const splinekit::bspline<long double> c(1, {0, 1, 2, 3, 4}, {2, 6, -2}, 1);
  EXPECT_EQ(c(1.5L)[0], 4.0L);
  const auto n = splinekit::nurbs<long double>::circle({0, 0}, 1);
  EXPECT_EQ(n(0.25L), (std::vector<long double>{0, 1}));
}

}  // namespace
