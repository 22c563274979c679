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

inline std::string scenarioPath(const std::string& file) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/scenarios/" + file;
}

/// The planar testbed's encoders as the lab scenario has them (RE 65 on the platform axes,
/// MX-28 on sr_joint1..4), with a perfect wrench path and no gauge path: tests set the rest.
inline InstrumentsDescription planarTestbedInstruments() {
  InstrumentsDescription d = loadScenario(scenarioPath("planar_lab.yaml")).instruments.value();
  d.wrench = {};
  return d;
}

inline PlantDescription planarSpaceRobotDescription() {
  return loadPlantFile(modelPath("planar_space_robot.yaml"));
}
inline PlantDescription planarTestbedDescription() { return loadPlantFile(modelPath("planar_testbed.yaml")); }
inline PlantDescription spatialTestbedDescription() {
  return loadPlantFile(modelPath("spatial_testbed.yaml"));
}

}  // namespace freefloat::test
