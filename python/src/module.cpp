// SPDX-License-Identifier: MIT
// splinekit._core: the compiled part of the Python package. The three library exceptions
// become Python exceptions of the package (InvalidInputError(ValueError),
// OutOfDomainError(ValueError), NumericalError(ArithmeticError)) with the C++ message.

#include "curve.hpp"
#include "surface.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "splinekit's compiled core (use the splinekit package)";
  py::register_exception<splinekit::invalid_input>(m, "InvalidInputError", PyExc_ValueError);
  py::register_exception<splinekit::out_of_domain>(m, "OutOfDomainError", PyExc_ValueError);
  py::register_exception<splinekit::numerical_error>(m, "NumericalError", PyExc_ArithmeticError);
  m.attr("version") = splinekit::version_string;
  splinekit_py::bind_forms(m);
  splinekit_py::bind_constructors(m);
  splinekit_py::bind_geometry(m);
  splinekit_py::bind_exact(m);
  splinekit_py::bind_fitting(m);
  splinekit_py::bind_smoothing(m);
  splinekit_py::bind_calculus(m);
  splinekit_py::bind_exchange(m);
  splinekit_py::bind_rotation(m);
  splinekit_py::bind_cad(m);
  splinekit_py::bind_surfaces(m);
  splinekit_py::bind_grids(m);
}
