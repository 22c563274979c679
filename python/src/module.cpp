// The compiled part of the Python module `freefloat` (docs/python.md); freefloat/__init__.py
// re-exports it with the pure-Python helpers.
#include "bindings.hpp"

PYBIND11_MODULE(_freefloat, m) {
  m.doc() = "freefloat: space robots on lab testbeds (docs/python.md)";
  m.attr("__version__") = FREEFLOAT_VERSION;
  freefloat::python::bindErrors(m);
  freefloat::python::bindDynamics(m);
  freefloat::python::bindScenarioRuns(m);
  freefloat::python::bindCampaigns(m);
}
