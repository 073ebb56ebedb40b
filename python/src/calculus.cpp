// SPDX-License-Identifier: MIT
// Calculus on every curve (calculus.hpp): definite integrals (NURBS: with the quadrature's
// error estimate), antiderivatives, the roots of s = y with flat pieces as intervals, extrema.
// The boundary policy codes are the package's: 0 raise, 1 clamp, 2 extrapolate.

#include <pybind11/stl.h>

#include "curve.hpp"

namespace splinekit_py {

namespace {

// The package's codes are the enum's values (0 error, 1 clamp, 2 extrapolate).
sk::boundary policy_of(int p) {
  if (p < 0 || p > 2) throw py::value_error("unknown boundary policy " + std::to_string(p));
  return static_cast<sk::boundary>(p);
}

py::tuple integrate(const curve& c, real a, real b, int policy, real tolerance) {
  sk::integral_result<real> r;
  {
    py::gil_scoped_release unlock;
    r = std::visit(
        [&](const auto& f) { return sk::integral_estimate(f, a, b, tolerance, policy_of(policy)); },
        c.form());
  }
  return py::make_tuple(to_array(r.value), r.error, r.intervals);
}

curve antiderivative(const curve& c, int nu) {
  py::gil_scoped_release unlock;
  return std::visit(
      [&](const auto& f) -> curve {
        using F = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<F, nurbs_t>) {
          sk::antiderivative(f, nu);  // throws invalid_input: no NURBS antiderivative
        } else {
          return curve(sk::antiderivative(f, nu));
        }
      },
      c.form());
}

py::tuple solve(const curve& c, real y, real a, real b, std::optional<std::size_t> component,
                int policy, bool discontinuity) {
  sk::solve_options o;
  o.component = component;
  o.bounds = policy_of(policy);
  o.discontinuity = discontinuity;
  sk::solve_result<real> r;
  {
    py::gil_scoped_release unlock;
    r = std::visit([&](const auto& f) { return sk::solve(f, y, a, b, o); }, c.form());
  }
  std::vector<real> iv;
  for (const auto& i : r.intervals) {
    iv.push_back(i.lo);
    iv.push_back(i.hi);
  }
  return py::make_tuple(to_array(r.roots), to_array(iv, r.intervals.size(), 2));
}

py::tuple extrema(const curve& c, real a, real b, std::optional<std::size_t> component, int policy,
                  bool ends) {
  sk::extrema_options o;
  o.component = component;
  o.bounds = policy_of(policy);
  o.ends = ends;
  sk::extrema_result<real> r;
  {
    py::gil_scoped_release unlock;
    r = std::visit([&](const auto& f) { return sk::extrema(f, a, b, o); }, c.form());
  }
  return py::make_tuple(to_array(r.minima), to_array(r.maxima));
}

}  // namespace

void bind_calculus(py::module_& m) {
  m.def("integrate", &integrate, py::arg("curve"), py::arg("a"), py::arg("b"), py::arg("policy"),
        py::arg("tolerance") = -1.0);
  m.def("antiderivative", &antiderivative, py::arg("curve"), py::arg("nu"));
  m.def("solve", &solve, py::arg("curve"), py::arg("y"), py::arg("a"), py::arg("b"),
        py::arg("component"), py::arg("policy"), py::arg("discontinuity"));
  m.def("extrema", &extrema, py::arg("curve"), py::arg("a"), py::arg("b"), py::arg("component"),
        py::arg("policy"), py::arg("ends"));
}

}  // namespace splinekit_py
