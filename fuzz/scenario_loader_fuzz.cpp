// libFuzzer target: arbitrary bytes as a scenario file, with the shipped models' directory as
// its base (so `include: planar_testbed.yaml` and `plant.urdf` resolve). A ConfigError, a
// UrdfError or another std::exception is a rejection, as it should be; a crash, a sanitizer
// report, a leak or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "freefloat/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)freefloat::loadScenarioString(text, "fuzz.yaml", FREEFLOAT_MODELS_DIR);
  } catch (const std::exception&) {
    // ConfigError, UrdfError, PlantError, ...: expected rejections with their messages.
  }
  return 0;
}
