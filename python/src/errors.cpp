// C++ errors as Python exceptions. The messages are what() unchanged, so Python shows the
// same "FILE:LINE:COL: key: problem; expected WHAT" as the command line.
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/urdf_compose.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/model_builder.hpp"
#include "freefloat/plant/plant.hpp"
#include "freefloat/sim/csv_logger.hpp"
#include "freefloat/sim/property_tree.hpp"
#include "freefloat/sim/simulation.hpp"

#include "bindings.hpp"

namespace freefloat::python {

void bindErrors(py::module_& m) {
  // pybind11 tries translators newest first: a subclass is registered after its base. Any other
  // std::runtime_error (a report that cannot be written, gnuplot missing) is a freefloat.Error.
  auto& error = py::register_exception<std::runtime_error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<ConfigError>(m, "ConfigError", error);
  py::register_exception<UrdfError>(m, "UrdfError", error);
  py::register_exception<UrdfCompositionError>(m, "UrdfCompositionError", error);
  py::register_exception<ModelError>(m, "ModelError", error);
  py::register_exception<PlantError>(m, "PlantError", error);
  py::register_exception<PropertyError>(m, "PropertyError", error);
  py::register_exception<LogError>(m, "LogError", error);
  py::register_exception<IntegrationError>(m, "IntegrationError", error);
  auto& simulation = py::register_exception<SimulationError>(m, "SimulationError", error);
  py::register_exception<LimitError>(m, "LimitError", simulation);
  py::register_exception<CallbackError>(m, "CallbackError", simulation);
}

}  // namespace freefloat::python
