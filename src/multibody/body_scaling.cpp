#include "freefloat/multibody/body_scaling.hpp"

#include <stdexcept>

namespace freefloat {

Model withScaledBodies(const Model& model, std::span<const std::string> bodies, double factor) {
  if (!(factor >= 0.0)) throw std::invalid_argument("withScaledBodies: factor must be >= 0");
  Model scaled = model;
  for (const std::string& name : bodies) {
    const auto id = model.bodyId(name);
    if (!id || *id == 0)
      throw std::invalid_argument("withScaledBodies: no body '" + name + "' in model '" + model.name() + "'");
    const Inertia& I = model.inertia(*id);
    // Scaling m, h = m·c and Ī together keeps the centre of mass and the radii of gyration.
    scaled =
        scaled.withInertia(*id, Inertia(factor * I.mass, factor * I.first_moment, factor * I.rotational));
  }
  return scaled;
}

Model withMassMomentsOnly(const Model& model, std::span<const std::string> bodies) {
  Model out = model;
  for (const std::string& name : bodies) {
    const auto id = model.bodyId(name);
    if (!id || *id == 0)
      throw std::invalid_argument("withMassMomentsOnly: no body '" + name + "' in model '" + model.name() +
                                  "'");
    const Inertia& I = model.inertia(*id);
    out = out.withInertia(*id, Inertia::fromCenterOfMass(I.mass, I.centerOfMass(), Matrix3::Zero()));
  }
  return out;
}

}  // namespace freefloat
