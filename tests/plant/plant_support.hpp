#pragma once
// Shared by the plant tests: the shipped plants, as models/*.yaml describe them.
#include <cstdlib>
#include <string>

#include "freefloat/io/scenario.hpp"

namespace freefloat::test {

inline std::string modelPath(const std::string& file) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/models/" + file;
}

inline PlantDescription planarSpaceRobotDescription() {
  return loadPlantFile(modelPath("planar_space_robot.yaml"));
}
inline PlantDescription planarTestbedDescription() { return loadPlantFile(modelPath("planar_testbed.yaml")); }
inline PlantDescription spatialTestbedDescription() {
  return loadPlantFile(modelPath("spatial_testbed.yaml"));
}

}  // namespace freefloat::test
