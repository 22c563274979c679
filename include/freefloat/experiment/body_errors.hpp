#pragma once
// A non-uniform model error (the campaign's `msr2`, docs/campaign.md): each named body's mass,
// centre of mass and inertia off by its own amount, as a lab-weighed robot's are. The thesis's
// MSR scales every body alike (withScaledBodies), which momentum balance hardly sees.
#include <span>
#include <string>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

struct BodyError {
  std::string body;
  double mass_scale = 1.0;               ///< m' = s_m m
  Vector3 com_offset = Vector3::Zero();  ///< m, in the body's frame: c' = c + δc
  double inertia_scale = 1.0;            ///< Ī'_c = s_I Ī_c, about the centre of mass
};

/// A copy of `model` with each error applied. Throws std::invalid_argument for an unknown body
/// or a scale that is not > 0.
Model withBodyErrors(const Model& model, std::span<const BodyError> errors);

}  // namespace freefloat
