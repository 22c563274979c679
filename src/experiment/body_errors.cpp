#include "freefloat/experiment/body_errors.hpp"

#include <stdexcept>

namespace freefloat {

Model withBodyErrors(const Model& model, std::span<const BodyError> errors) {
  Model out = model;
  for (const BodyError& e : errors) {
    const auto id = model.bodyId(e.body);
    if (!id || *id == 0)
      throw std::invalid_argument("withBodyErrors: no body '" + e.body + "' in model '" + model.name() + "'");
    if (!(e.mass_scale > 0.0) || !(e.inertia_scale > 0.0))
      throw std::invalid_argument("withBodyErrors: '" + e.body + "': scales must be > 0");
    // The inertia about the CoM, scaled, then carried to the moved CoM (Steiner inside
    // fromCenterOfMass): a positive scale keeps it a physical inertia.
    const Inertia& I = model.inertia(*id);
    out =
        out.withInertia(*id, Inertia::fromCenterOfMass(e.mass_scale * I.mass, I.centerOfMass() + e.com_offset,
                                                       e.inertia_scale * I.rotationalAboutCenterOfMass()));
  }
  return out;
}

}  // namespace freefloat
