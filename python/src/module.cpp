// The extension module polydem._polydem; the package polydem (python/polydem/__init__.py)
// re-exports it.
#include <pybind11/pybind11.h>

#include "errors.hpp"

namespace polydem::python {
void add_plugins(pybind11::module_& m);
void add_simulation(pybind11::module_& m);
}  // namespace polydem::python

PYBIND11_MODULE(_polydem, m) {
  m.doc() = "polydem's engine: Simulation, plugins(), and the errors it raises";
  polydem::python::add_errors(m);
  polydem::python::add_plugins(m);
  polydem::python::add_simulation(m);
}
