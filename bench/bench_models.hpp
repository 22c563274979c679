#pragma once
// The benchmark's models: the shipped URDFs, and the armature-only variant that MuJoCo can
// represent exactly.
#include <string>

#include "freefloat/multibody/model_builder.hpp"

namespace freefloat::bench {

struct LoadedModel {
  Model model;
  std::string source;  ///< "models/x.urdf"
};

/// models/spatial_testbed.urdf, fixed base, nv = 19: iiwa + 6-axis sensor + SR arm.
LoadedModel spatialTestbed();
/// models/space_robot_spatial.urdf, free-flyer root, nv = 12.
LoadedModel spaceRobotSpatial();
/// models/planar_testbed.urdf, fixed base, nv = 11.
LoadedModel planarTestbed();
/// models/space_robot_planar.urdf, planar root, nv = 8 (cross-check only).
LoadedModel spaceRobotPlanar();

/// The same tree rebuilt with each drive's rotor folded into its joint's armature
/// (armature += N²·J_m, rotor_inertia = 0) and Coulomb friction dropped: what MuJoCo
/// represents, so both engines have the same physics. Frames are not carried over.
Model rotorsAsArmature(const Model& model);

}  // namespace freefloat::bench
