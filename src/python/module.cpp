// parkrl._core: the C++ side of the Python package in python/parkrl
// (docs/python.md). Bad input is parkrl.InputError, a ValueError with the
// CLI's located message; other failures are RuntimeError.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "core/error.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "parkrl's environments, scenario generator, planner and policies (C++)";
  pybind11::register_exception<parkrl::InputError>(m, "InputError", PyExc_ValueError);
  parkrl::python::bind_env(m);
  parkrl::python::bind_vec_env(m);
  parkrl::python::bind_scenarios(m);
  parkrl::python::bind_policy(m);
}
