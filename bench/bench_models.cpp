#include "bench_models.hpp"

#include <stdexcept>
#include <vector>

#include "freefloat/io/urdf_loader.hpp"

namespace freefloat::bench {

namespace {

LoadedModel load(const std::string& file, RootJoint root) {
  const std::string path = std::string(FREEFLOAT_SOURCE_DIR) + "/models/" + file;
  return {loadUrdf(path, UrdfOptions{.root = root}), "models/" + file};  // throws UrdfError
}

}  // namespace

LoadedModel spatialTestbed() { return load("spatial_testbed.urdf", RootJoint::Fixed); }
LoadedModel spaceRobotSpatial() { return load("space_robot_spatial.urdf", RootJoint::FreeFlyer); }
LoadedModel planarTestbed() { return load("planar_testbed.urdf", RootJoint::Fixed); }
LoadedModel spaceRobotPlanar() { return load("space_robot_planar.urdf", RootJoint::Planar); }

Model rotorsAsArmature(const Model& model) {
  ModelBuilder b(model.name() + "_armature");
  b.setGravity(model.gravity());
  std::vector<int> id(static_cast<std::size_t>(model.nbodies()), 0);  // Model body → builder id
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    JointSpec s;
    s.name = j.name;
    s.type = j.type;
    s.placement = j.placement;
    s.axis = j.axis;
    s.armature = j.armature + j.gear_ratio * j.gear_ratio * j.rotor_inertia;
    s.viscous_friction = j.viscous_friction;
    s.compliance = j.compliance;
    s.limits = j.limits;
    id[i] = b.addBody(model.bodyName(i), id[j.parent], s, model.inertia(i));
  }
  return b.build();
}

}  // namespace freefloat::bench
