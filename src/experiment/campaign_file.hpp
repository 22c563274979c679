#pragma once
// What the campaign files (planar, spatial) read alike: name lists, plant files, the integrator.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "freefloat/experiment/excitation_sets.hpp"
#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/scenario.hpp"

namespace freefloat::experiment_detail {

inline std::vector<std::string> readNames(const ConfigReader& r) {
  std::vector<std::string> names;
  for (const ConfigReader& item : r.items()) names.push_back(item.string());
  return names;
}

/// The plant file `r` names; `patch` (a map, the campaign's `testbed_plant`) is merged over
/// its `plant:` section first, as a scenario's own keys are over an included file's.
inline PlantDescription readPlant(const ConfigReader& r, const std::optional<ConfigReader>& patch = {}) {
  const std::filesystem::path file = r.filePath();
  try {
    if (!patch) return loadPlantFile(file);
    if (!patch->node().isMap()) throw patch->error("is not a map", "plant keys (docs/scenario.md, plant)");
    ConfigNode root = loadConfigFile(file);
    ConfigNode over;
    over.kind = ConfigNode::Kind::Map;
    over.source = patch->node().source;
    over.entries.push_back({"plant", patch->node()});
    mergeConfig(root, over);
    return interpretScenario(root, file).plant;
  } catch (const ConfigError&) {
    throw;  // already names its own file and line
  } catch (const std::exception& e) {
    throw r.error(e.what());
  }
}

/// A seed: a whole number in [0, 9e15] (a double holds it exactly).
inline std::uint64_t wholeNumber(const ConfigReader& r) {
  const double n = r.number(0, 9.0e15, "");
  if (n != std::floor(n)) throw r.error("is not a whole number", "a seed: an integer >= 0");
  return static_cast<std::uint64_t>(n);
}

/// `sets` (a sets file or a Lua generator, relative to the campaign file) and `sets_seed` (a
/// whole number, default 1), checked against the SR's inputs and driven joints.
inline std::vector<ExcitationSet> readSets(const ConfigReader& campaign, const PlantDescription& space_robot,
                                           std::filesystem::path& file) {
  file = campaign.at("sets").filePath();
  std::vector<std::string> driven;
  driven.reserve(space_robot.drives.size());
  for (const DriveSpec& d : space_robot.drives) driven.push_back(d.joint);
  std::uint64_t seed = 1;
  if (auto s = campaign.optional("sets_seed")) seed = wholeNumber(*s);
  return loadExcitationSets(file, Plant(space_robot).inputNames(), driven, seed);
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
