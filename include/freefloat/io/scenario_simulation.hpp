#pragma once
// A scenario made a run: its plant, inputs and instruments in a Simulation, its controllers
// bound to it, its script attached. What `freefloat run`, `validate` and the Python module
// run; the log is the caller's to open (it may log elsewhere, or not at all).
#include <memory>

#include "freefloat/io/scenario.hpp"
#include "freefloat/sim/simulation.hpp"

namespace freefloat {

/// Throws what Simulation's constructor and makeController throw for a scenario whose parts do
/// not fit.
std::unique_ptr<Simulation> makeSimulation(const Scenario& scenario);

}  // namespace freefloat
