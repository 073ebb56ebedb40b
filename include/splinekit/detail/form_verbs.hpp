// SPDX-License-Identifier: MIT
#pragma once
// The evaluation verbs every form shares (docs/vocabulary.md), written once on top of the
// form's own allocation-free point evaluation `eval(u, out, k, b)` and `dim()`: the
// allocating point forms s(u) and s.derivative(u, k), the fixed-size s.at<N>(u, k), the
// 1-D s.value(u, k), the span forms s(us, out) and s.eval(us, out, k), and all orders
// s.derivatives(u, n, out). A form inherits them (CRTP) and brings the overloads it shares
// with its own members into scope with `using`. Not API.

#include <array>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <vector>

namespace splinekit::detail {

template <class Form, class Real>
class form_verbs {
 public:
  /// The point at u: dim() values.
  [[nodiscard]] std::vector<Real> operator()(Real u, boundary b = boundary::error) const {
    std::vector<Real> out(self().dim());
    self().eval(u, std::span<Real>(out), 0, b);
    return out;
  }
  /// The k-th derivative at u (k = 0: the point): dim() values.
  [[nodiscard]] std::vector<Real> derivative(Real u, int k = 1,
                                             boundary b = boundary::error) const {
    std::vector<Real> out(self().dim());
    self().eval(u, std::span<Real>(out), k, b);
    return out;
  }
  /// The k-th derivative at u as a fixed-size point, without allocation.
  /// @throws invalid_input  N != dim()
  template <std::size_t N>
  [[nodiscard]] std::array<Real, N> at(Real u, int k = 0, boundary b = boundary::error) const {
    if (N != self().dim())
      throw invalid_input(cat("at<", N, ">: the curve has dim = ", self().dim()));
    std::array<Real, N> out{};
    self().eval(u, std::span<Real>(out), k, b);
    return out;
  }
  /// The k-th derivative at u of a 1-D form, as a number.
  /// @throws invalid_input  dim() != 1
  [[nodiscard]] Real value(Real u, int k = 0, boundary b = boundary::error) const {
    if (self().dim() != 1)
      throw invalid_input(cat("value(u): the curve has dim = ", self().dim(),
                              "; use eval(u, out) or at<N>(u) for points"));
    Real out{};
    self().eval(u, std::span<Real>(&out, 1), k, b);
    return out;
  }
  /// The points at every us[i] into out[i * dim() + c]: eval(us, out, 0, b).
  void operator()(std::span<const Real> us, std::span<Real> out,
                  boundary b = boundary::error) const {
    self().eval(us, out, 0, b);
  }
  /// The k-th derivative at every us[i] into out[i * dim() + c], bit for bit the point
  /// evaluation's, without allocation; a bad parameter throws naming its index.
  /// @throws invalid_input  out.size() < us.size() * dim(), k < 0
  /// @throws out_of_domain  us[i] outside the domain under boundary::error, or not finite
  void eval(std::span<const Real> us, std::span<Real> out, int k = 0,
            boundary b = boundary::error) const {
    (void)derivative_order(k);
    const std::size_t d = self().dim();
    require_output(out, us.size(), d);
    for (std::size_t i = 0; i < us.size(); ++i) {
      try {
        self().eval(us[i], out.subspan(i * d, d), k, b);
      } catch (const out_of_domain&) {
        if (!is_finite(us[i])) throw out_of_domain(cat("u[", i, "] = ", us[i], " is not finite"));
        const interval<Real> dom = self().domain();
        throw out_of_domain(
            cat("u[", i, "] = ", us[i], " is outside the domain [", dom.lo, ", ", dom.hi, "]"));
      }
    }
  }
  /// The point and its derivatives of orders 1..n at u into out[k * dim() + c] ((n + 1) * dim()
  /// values).
  /// @throws invalid_input  n < 0, out.size() < (n + 1) * dim()
  void derivatives(Real u, int n, std::span<Real> out, boundary b = boundary::error) const {
    const std::size_t nn = derivative_order(n), d = self().dim();
    require_output(out, nn + 1, d);
    for (std::size_t k = 0; k <= nn; ++k)
      self().eval(u, out.subspan(k * d, d), static_cast<int>(k), b);
  }

 private:
  [[nodiscard]] const Form& self() const noexcept { return static_cast<const Form&>(*this); }
};

}  // namespace splinekit::detail
