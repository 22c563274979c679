#pragma once
// What every campaign run shares: the plant's inputs with their saturation and a set's
// excitations, and the ideal instruments of the thesis's simulations.
#include "freefloat/experiment/excitation_sets.hpp"
#include "freefloat/plant/instruments.hpp"
#include "freefloat/sim/run_spec.hpp"

namespace freefloat {

// The run's inputs: every plant input saturated at its drive's supply or its thruster's
// range, the set's excitation on those it names (none in HIL: the tracker drives the SR's
// joints and the reference carries the thrusters' effect).
inline std::vector<InputSpec> inputSpecs(const PlantDescription& d, const ExcitationSet& set, bool excite) {
  std::vector<InputSpec> specs;
  specs.reserve(d.drives.size() + static_cast<std::size_t>(d.thrusters.size()));
  for (const DriveSpec& drive : d.drives)
    specs.push_back({.name = "V:" + drive.joint,
                     .min = -drive.drive.motor.voltage_limit,
                     .max = drive.drive.motor.voltage_limit});
  for (const Thruster& t : d.thrusters.thrusters())
    specs.push_back(
        {.name = "T" + std::to_string(specs.size() - d.drives.size() + 1), .min = 0.0, .max = t.max_thrust});
  if (excite)
    for (const InputExcitation& e : set.inputs)
      for (InputSpec& s : specs)
        if (s.name == e.input) s.excitation = e.excitation;
  return specs;
}

// Ideal instruments (the thesis's simulations): the true wrench, exact encoders on every
// driven joint.
inline InstrumentsDescription idealInstruments(const PlantDescription& d) {
  InstrumentsDescription in;
  for (const DriveSpec& drive : d.drives) in.encoders.push_back({drive.joint, Encoder(1.0), true});
  return in;
}

}  // namespace freefloat
