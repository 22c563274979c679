#pragma once
// What the campaign files (planar, spatial) read alike: name lists, plant files, the integrator.
#include <string>
#include <vector>

#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/scenario.hpp"

namespace freefloat::experiment_detail {

inline std::vector<std::string> readNames(const ConfigReader& r) {
  std::vector<std::string> names;
  for (const ConfigReader& item : r.items()) names.push_back(item.string());
  return names;
}

inline PlantDescription readPlant(const ConfigReader& r) {
  const std::filesystem::path file = r.filePath();
  try {
    return loadPlantFile(file);
  } catch (const ConfigError&) {
    throw;  // already names its own file and line
  } catch (const std::exception& e) {
    throw r.error(e.what());
  }
}

/// `integrator: {kind, step, rtol, atol}`, over the defaults in `options`.
inline void readIntegrator(const ConfigReader& i, IntegratorOptions& options) {
  i.expectKeys({"kind", "step", "rtol", "atol"});
  options.kind = parseIntegratorKind(i.at("kind").choice({"rk4", "dopri5", "rosenbrock2", "ros2"}));
  if (auto v = i.optional("step")) options.step = v->positive("s");
  if (auto v = i.optional("rtol")) options.rtol = v->positive("");
  if (auto v = i.optional("atol")) options.atol = v->positive("");
}

}  // namespace freefloat::experiment_detail
