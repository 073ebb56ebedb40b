// SPDX-License-Identifier: MIT
#pragma once
// The one C++ object the Python package wraps: a curve in one of the library's forms (ppoly,
// bspline, nurbs) with its batch evaluators, built on first use and kept. Every call into the
// C++ library's names lives in this file and the three binding files (forms.cpp,
// constructors.cpp, geometry.cpp), so a rename of the C++ API touches only them.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <mutex>
#include <splinekit/splinekit.hpp>
#include <string>
#include <variant>
#include <vector>

namespace splinekit_py {

namespace py = pybind11;
namespace sk = splinekit;

using real = double;
using ppoly_t = sk::ppoly<real>;
using bspline_t = sk::bspline<real>;
using nurbs_t = sk::nurbs<real>;
using form_t = std::variant<ppoly_t, bspline_t, nurbs_t>;

// A C-contiguous float64 array: pybind11 converts (copies) anything else once, at the boundary.
using farray = py::array_t<double, py::array::c_style | py::array::forcecast>;

class curve {
 public:
  explicit curve(form_t f) : form_(std::make_shared<form_t>(std::move(f))) {}

  [[nodiscard]] const form_t& form() const noexcept { return *form_; }
  [[nodiscard]] std::string kind() const {
    return std::visit(
        [](const auto& c) -> std::string {
          using C = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<C, ppoly_t>) return "ppoly";
          if constexpr (std::is_same_v<C, bspline_t>) return "bspline";
          return "nurbs";
        },
        *form_);
  }
  [[nodiscard]] std::size_t dim() const {
    return std::visit([](const auto& c) { return c.dim(); }, *form_);
  }
  [[nodiscard]] int degree() const {
    return std::visit([](const auto& c) { return c.degree(); }, *form_);
  }
  [[nodiscard]] sk::interval<real> domain() const {
    return std::visit([](const auto& c) { return c.domain(); }, *form_);
  }

  // The evaluator of derivative nu, built once (under a lock: threads may share a curve).
  [[nodiscard]] std::shared_ptr<const sk::batch_evaluator<real>> evaluator(int nu) const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    auto it = state_->evaluators.find(nu);
    if (it != state_->evaluators.end()) return it->second;
    auto ev = std::visit(
        [nu](const auto& c) { return std::make_shared<const sk::batch_evaluator<real>>(c, nu); },
        *form_);
    state_->evaluators.emplace(nu, ev);
    return ev;
  }

 private:
  struct state {
    std::mutex mutex;
    std::map<int, std::shared_ptr<const sk::batch_evaluator<real>>> evaluators;
  };
  // The form is shared (immutable) and outlives every evaluator: a ppoly evaluator refers to
  // the ppoly's coefficients.
  std::shared_ptr<const form_t> form_;
  std::shared_ptr<state> state_ = std::make_shared<state>();
};

// Helpers shared by the binding files.
[[nodiscard]] inline std::vector<real> to_vector(const farray& a) {
  return std::vector<real>(a.data(), a.data() + a.size());
}
[[nodiscard]] inline std::span<const real> to_span(const farray& a) {
  return std::span<const real>(a.data(), static_cast<std::size_t>(a.size()));
}
// A (rows, cols) array from a flat vector.
[[nodiscard]] inline py::array_t<real> to_array(std::span<const real> v, std::size_t rows,
                                                std::size_t cols) {
  py::array_t<real> a({rows, cols});
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}
[[nodiscard]] inline py::array_t<real> to_array(std::span<const real> v) {
  py::array_t<real> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}
// Rows of a 2-D array (n, d); refuses any other rank.
inline std::size_t columns_of(const farray& a, const char* name) {
  if (a.ndim() != 2)
    throw py::value_error(std::string(name) + " must be a 2-D array (points, coordinates), got " +
                          std::to_string(a.ndim()) + " dimensions");
  return static_cast<std::size_t>(a.shape(1));
}

// A cubic end condition from the package's code: 0 not-a-knot, 1 natural, 2 first derivative,
// 3 second derivative, 4 periodic; values one per column (empty: zero).
template <class R>
sk::cubic_end<R> cubic_end_of(int kind, std::vector<R> values) {
  switch (kind) {
    case 0:
      return sk::cubic_end<R>::not_a_knot();
    case 1:
      return sk::cubic_end<R>::natural();
    case 2:
      return sk::cubic_end<R>::first_derivative(std::move(values));
    case 3:
      return sk::cubic_end<R>::second_derivative(std::move(values));
    case 4:
      return sk::cubic_end<R>::periodic();
    default:
      throw py::value_error("unknown end condition kind " + std::to_string(kind));
  }
}

// The ppoly inside a Hermite-family spline (to_ppoly is found by argument-dependent lookup).
template <class H>
auto pieces_of(H&& h) {
  return to_ppoly(std::forward<H>(h));
}

void bind_forms(py::module_& m);
void bind_constructors(py::module_& m);
void bind_geometry(py::module_& m);
void bind_exact(py::module_& m);
void bind_fitting(py::module_& m);
void bind_smoothing(py::module_& m);
void bind_calculus(py::module_& m);
void bind_exchange(py::module_& m);
void bind_rotation(py::module_& m);  // rotations, glTF samplers
void bind_cad(py::module_& m);       // the CAD curve toolkit

}  // namespace splinekit_py
