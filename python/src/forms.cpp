// SPDX-License-Identifier: MIT
// The forms: building a curve from its numbers, reading them back, batch evaluation, and the
// form-to-form operations (derivative curves, knots, conversions).

#include <pybind11/stl.h>

#include "curve.hpp"
#include "result_buffer.hpp"

namespace splinekit_py {

namespace {

sk::boundary policy_of(int p) {
  switch (p) {
    case 0:
      return sk::boundary::error;
    case 1:
      return sk::boundary::clamp;
    case 2:
      return sk::boundary::extrapolate;
    case 3:
      return sk::boundary::periodic;
    default:
      throw py::value_error(
          "policy must be 0 (error), 1 (clamp), 2 (extrapolate) or 3 (periodic), got " +
          std::to_string(p));
  }
}

std::size_t degree_of(int k) {
  if (k < 0) throw sk::invalid_input("degree k = " + std::to_string(k) + " must be >= 0");
  return static_cast<std::size_t>(k);
}

curve make_ppoly(const farray& x, const farray& c) {
  if (x.ndim() != 1) throw py::value_error("breakpoints must be a 1-D array");
  if (c.ndim() != 3)
    throw py::value_error("coefficients must be a 3-D array (segments, order, dim)");
  auto xv = to_vector(x);
  auto cv = to_vector(c);
  const auto order = static_cast<std::size_t>(c.shape(1)),
             dim = static_cast<std::size_t>(c.shape(2));
  if (static_cast<std::size_t>(c.shape(0)) + 1 != xv.size())
    throw sk::invalid_input("coefficients has " + std::to_string(c.shape(0)) + " segments; " +
                            std::to_string(xv.size()) + " breakpoints need " +
                            std::to_string(xv.size() > 0 ? xv.size() - 1 : 0));
  py::gil_scoped_release unlock;
  return curve(ppoly_t(std::move(xv), std::move(cv), order, dim));
}

curve make_bspline(const farray& t, const farray& c, int k) {
  if (t.ndim() != 1) throw py::value_error("knots t must be a 1-D array");
  const std::size_t dim = columns_of(c, "control points");
  auto tv = to_vector(t);
  auto cv = to_vector(c);
  degree_of(k);
  py::gil_scoped_release unlock;
  return curve(bspline_t(k, std::move(tv), std::move(cv), dim));
}

curve make_nurbs(const farray& t, const farray& c, const farray& w, int k) {
  if (t.ndim() != 1) throw py::value_error("knots t must be a 1-D array");
  if (w.ndim() != 1) throw py::value_error("weights must be a 1-D array");
  const std::size_t dim = columns_of(c, "control points");
  degree_of(k);
  auto tv = to_vector(t);
  auto cv = to_vector(c);
  auto wv = to_vector(w);
  py::gil_scoped_release unlock;
  return curve(nurbs_t(k, std::move(tv), std::move(cv), std::move(wv), dim));
}

// Evaluates derivative nu at every x into a (size, dim) array, `out` when given.
py::array_t<real> evaluate(const curve& c, const farray& x, int nu, int policy,
                           std::optional<py::array_t<real>> out, unsigned threads, int stores) {
  if (nu < 0)
    throw sk::invalid_input("derivative order nu = " + std::to_string(nu) + " must be >= 0");
  if (threads == 0) throw py::value_error("threads must be >= 1");
  if (stores < 0 || stores > 2)
    throw py::value_error("stores must be 0 (automatic), 1 (cached) or 2 (streaming), got " +
                          std::to_string(stores));
  const auto n = static_cast<std::size_t>(x.size());
  const std::size_t dim = c.dim();
  py::array_t<real> result;
  if (out) {
    result = *out;
    if (!(result.flags() & py::array::c_style) || !result.writeable())
      throw py::value_error("out must be a writeable C-contiguous float64 array");
    if (static_cast<std::size_t>(result.size()) != n * dim)
      throw py::value_error("out has " + std::to_string(result.size()) + " values; " +
                            std::to_string(n) + " points in dim " + std::to_string(dim) + " need " +
                            std::to_string(n * dim));
  } else {
    result = new_result(n, dim);
  }
  const sk::batch_options o{.policy = policy_of(policy),
                            .threads = threads,
                            .stores = static_cast<sk::batch_stores>(stores)};
  const std::span<const real> u(x.data(), n);
  const std::span<real> dst(result.mutable_data(), n * dim);
  {
    py::gil_scoped_release unlock;
    const auto ev = c.evaluator(nu);
    (*ev)(u, dst, o);
  }
  return result;
}

// The derivative ppoly: derivative_curve is the vocabulary's name (docs/vocabulary.md), older
// headers call it derivative_ppoly (a template, so that the test is on a dependent type).
template <class P>
P derivative_of(const P& p, int nu) {
  if constexpr (requires { p.derivative_curve(nu); })
    return p.derivative_curve(nu);
  else
    return p.derivative_ppoly(nu);
}

template <class F>
curve map_bspline(const curve& c, const char* what, F&& f) {
  if (const auto* b = std::get_if<bspline_t>(&c.form())) {
    py::gil_scoped_release unlock;
    return curve(f(*b));
  }
  if (const auto* n = std::get_if<nurbs_t>(&c.form())) {
    py::gil_scoped_release unlock;
    return curve(nurbs_t(f(n->homogeneous())));
  }
  throw py::type_error(std::string(what) +
                       " needs a B-spline or NURBS curve; convert a ppoly with to_bspline()");
}

}  // namespace

void bind_forms(py::module_& m) {
  m.def(
      "release_buffers", [] { return release_kept_result() + splinekit::release_buffers(); },
      "Frees the buffers splinekit keeps for reuse: the result buffer batch evaluation keeps\n"
      "(one, up to 256 MB, kept after a result of 32 MB or more is freed) and the library's\n"
      "large arrays (up to 4, 128 MB in all, kept after coefficients or tables of 2 MB or more\n"
      "are freed); returns the bytes released (0: none kept).");
  py::class_<curve>(m, "Curve",
                    "A curve in one of splinekit's forms (internal; use the package's classes).")
      .def_static("from_ppoly", &make_ppoly, py::arg("breakpoints"), py::arg("coefficients"))
      .def_static("from_bspline", &make_bspline, py::arg("t"), py::arg("c"), py::arg("k"))
      .def_static("from_nurbs", &make_nurbs, py::arg("t"), py::arg("c"), py::arg("w"), py::arg("k"))
      .def_property_readonly("kind", &curve::kind)
      .def_property_readonly("dim", &curve::dim)
      .def_property_readonly("degree", &curve::degree)
      .def_property_readonly("domain",
                             [](const curve& c) {
                               const auto d = c.domain();
                               return py::make_tuple(d.lo, d.hi);
                             })
      .def("eval", &evaluate, py::arg("x"), py::arg("nu") = 0, py::arg("policy") = 0,
           py::arg("out") = py::none(), py::arg("threads") = 1u, py::arg("stores") = 0)
      .def_static("_set_result_alloc", [](int mode) { result_alloc_mode() = mode; })
      .def("breakpoints",
           [](const curve& c) {
             if (const auto* p = std::get_if<ppoly_t>(&c.form())) return to_array(p->breakpoints());
             return to_array(std::visit(
                 [](const auto& f) -> std::vector<real> {
                   if constexpr (std::is_same_v<std::decay_t<decltype(f)>, ppoly_t>)
                     return {};
                   else
                     return f.knots().breakpoints();
                 },
                 c.form()));
           })
      .def("coefficients",
           [](const curve& c) {
             const auto& p = std::get<ppoly_t>(c.form());
             py::array_t<real> a({p.segments(), p.order(), p.dim()});
             std::copy(p.coefficients().begin(), p.coefficients().end(), a.mutable_data());
             return a;
           })
      .def("knots",
           [](const curve& c) {
             return std::visit(
                 [](const auto& f) -> py::array_t<real> {
                   if constexpr (std::is_same_v<std::decay_t<decltype(f)>, ppoly_t>)
                     throw py::type_error("a ppoly has breakpoints, not knots");
                   else
                     return to_array(f.knots().values());
                 },
                 c.form());
           })
      .def("control_points",
           [](const curve& c) {
             return std::visit(
                 [](const auto& f) -> py::array_t<real> {
                   if constexpr (std::is_same_v<std::decay_t<decltype(f)>, ppoly_t>)
                     throw py::type_error("a ppoly has coefficients, not control points");
                   else
                     return to_array(f.control_points(), f.size(), f.dim());
                 },
                 c.form());
           })
      .def("weights",
           [](const curve& c) {
             const auto* n = std::get_if<nurbs_t>(&c.form());
             if (!n) throw py::type_error("only a NURBS curve has weights");
             return to_array(n->weights());
           })
      .def(
          "derivative_curve",
          [](const curve& c, int nu) {
            if (const auto* p = std::get_if<ppoly_t>(&c.form())) {
              py::gil_scoped_release unlock;
              return curve(derivative_of(*p, nu));
            }
            if (const auto* b = std::get_if<bspline_t>(&c.form())) {
              py::gil_scoped_release unlock;
              return curve(b->derivative_curve(nu));
            }
            throw py::type_error("the derivative of a NURBS curve is not a NURBS curve");
          },
          py::arg("nu") = 1)
      .def("to_ppoly",
           [](const curve& c) {
             if (const auto* p = std::get_if<ppoly_t>(&c.form())) return curve(*p);
             if (const auto* b = std::get_if<bspline_t>(&c.form())) {
               py::gil_scoped_release unlock;
               return curve(sk::to_ppoly(*b));
             }
             throw py::type_error("a NURBS curve is rational: it has no piecewise-polynomial form");
           })
      .def(
          "to_bspline",
          [](const curve& c, bool bezier, std::optional<real> tolerance) {
            if (const auto* p = std::get_if<ppoly_t>(&c.form())) {
              const auto k = bezier ? sk::bspline_knots::bezier : sk::bspline_knots::minimal;
              py::gil_scoped_release unlock;
              return curve(sk::to_bspline(
                  *p, k, tolerance.value_or(sk::default_conversion_tolerance<real>())));
            }
            return c;
          },
          py::arg("bezier") = false, py::arg("tolerance") = py::none())
      .def(
          "insert_knot",
          [](const curve& c, real u, std::size_t times) {
            return map_bspline(c, "insert_knot",
                               [&](const bspline_t& b) { return b.insert_knot(u, times); });
          },
          py::arg("u"), py::arg("times") = 1)
      .def("refine",
           [](const curve& c, const farray& knots) {
             auto k = to_vector(knots);
             return map_bspline(c, "refine", [&](const bspline_t& b) { return b.refine(k); });
           })
      .def(
          "elevate",
          [](const curve& c, std::size_t times) {
            return map_bspline(c, "elevate", [&](const bspline_t& b) { return b.elevate(times); });
          },
          py::arg("times") = 1)
      .def("split",
           [](const curve& c, real u) {
             std::optional<curve> right;
             curve left = map_bspline(c, "split", [&](const bspline_t& b) {
               auto [l, r] = b.split(u);
               right.emplace(curve(std::move(r)));
               return l;
             });
             if (std::holds_alternative<nurbs_t>(left.form()))
               right.emplace(curve(nurbs_t(std::get<bspline_t>(right->form()))));
             return py::make_tuple(left, *right);
           })
      .def(
          "remove_knot",
          [](const curve& c, real u, std::size_t times, real tolerance) {
            std::size_t removed = 0;
            curve r = map_bspline(c, "remove_knot", [&](const bspline_t& b) {
              auto res = b.remove_knot(u, times, tolerance);
              removed = res.removed;
              return std::move(res.curve);
            });
            return py::make_tuple(r, removed);
          },
          py::arg("u"), py::arg("times") = 1, py::arg("tolerance") = 0.0)
      .def("homogeneous", [](const curve& c) {
        const auto* n = std::get_if<nurbs_t>(&c.form());
        if (!n) throw py::type_error("only a NURBS curve has a homogeneous form");
        return curve(n->homogeneous());
      });
}

}  // namespace splinekit_py
