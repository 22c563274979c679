#include "freefloat/io/scenario_simulation.hpp"

namespace freefloat {

std::unique_ptr<Simulation> makeSimulation(const Scenario& scenario) {
  auto sim = std::make_unique<Simulation>(scenario.plant, scenario.run, scenario.instruments);
  for (const ControllerSpec& spec : scenario.controllers)
    sim->addController(makeController(spec, sim->controlContext()));
  // After the controllers, so that the script can read their /controller/ signals.
  if (scenario.script)
    sim->addHook(
        std::make_unique<ScenarioScript>(*scenario.script, sim->properties(), sim->controlContext()));
  return sim;
}

}  // namespace freefloat
