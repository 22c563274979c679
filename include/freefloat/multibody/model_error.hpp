#pragma once
// Model error for the HIL studies: the MSR is the ASR with chosen bodies' mass moments
// scaled (+10 % in the thesis, Chapter IV), so that its centres of mass stay where they are.
#include <span>
#include <string>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// A copy of `model` with the mass, first mass moment and rotational inertia of each named
/// body multiplied by `factor` (> 0). Throws std::invalid_argument for an unknown name.
Model withScaledBodies(const Model& model, std::span<const std::string> bodies, double factor);

}  // namespace freefloat
