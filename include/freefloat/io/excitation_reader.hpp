#pragma once
// An input's excitation as scenario and excitation-set files write it: exactly one of
// {constant: V}, {sine: {amplitude, frequency (Hz) | omega (rad/s), phase, offset}},
// {step: {time, value, initial}} (docs/scenario.md).
#include "freefloat/io/config_reader.hpp"
#include "freefloat/sim/run_spec.hpp"

namespace freefloat {

Excitation readExcitation(const ConfigReader& r);

}  // namespace freefloat
