#pragma once
// Shared by the plant tests: the shipped models as plants.
#include <cstdlib>
#include <string>

#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/plant/testbed_models.hpp"

namespace freefloat::test {

inline std::string modelPath(const std::string& file) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/models/" + file;
}

inline PlantDescription planarSpaceRobotDescription() {
  return planarSpaceRobot(loadUrdf(modelPath("space_robot_planar.urdf"), {RootJoint::Planar}));
}
inline PlantDescription planarTestbedDescription() {
  return planarTestbed(loadUrdf(modelPath("planar_testbed.urdf")));
}
inline PlantDescription spatialTestbedDescription() {
  return spatialTestbed(loadUrdf(modelPath("spatial_testbed.urdf")));
}

}  // namespace freefloat::test
