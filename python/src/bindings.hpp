#pragma once
// The parts of the Python module, one concept a file; module.cpp calls each once.
#include <pybind11/pybind11.h>

namespace freefloat::python {

namespace py = pybind11;

/// freefloat.Error and its subclasses, one per C++ error type, what() kept as the message.
void bindErrors(py::module_& m);
/// Model, Data, load_urdf and the algorithms on numpy arrays.
void bindDynamics(py::module_& m);
/// Scenario, load_scenario and its runs, recorded into numpy arrays.
void bindScenarioRuns(py::module_& m);
/// The campaigns, run to a report folder.
void bindCampaigns(py::module_& m);

}  // namespace freefloat::python
