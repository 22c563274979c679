#pragma once
// Body scaling, the model error of the HIL studies: the MSR is the ASR with chosen bodies'
// mass moments scaled (+10 % in the thesis, Chapter IV), so that its centres of mass stay where they are.
#include <span>
#include <string>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// A copy of `model` with the mass, first mass moment and rotational inertia of each named
/// body multiplied by `factor` (≥ 0; 0 leaves the bodies massless: a platform's own model,
/// without what it carries). Throws std::invalid_argument for an unknown name.
Model withScaledBodies(const Model& model, std::span<const std::string> bodies, double factor);

/// A copy of `model` in which each named body keeps its mass and first mass moment only: a
/// point mass at its centre of mass. What a lab can weigh and balance of an SR, without its
/// inertia tensors (III.73-74): any algorithm run on it can only use the G-vector parameters.
Model withMassMomentsOnly(const Model& model, std::span<const std::string> bodies);

}  // namespace freefloat
