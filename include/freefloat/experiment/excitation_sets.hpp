#pragma once
// Excitation sets for the planar campaign (Chapter IV): each set is what the SR does in one
// run, the same free-floating and on the testbed: excitations on its inputs (arm and wheel
// voltages, thrusts) and, for the tracking tests, targets for its own joint servo. The file
// format is in docs/campaign.md.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/joint_pd.hpp"
#include "freefloat/sim/run_spec.hpp"

namespace freefloat {

struct InputExcitation {
  std::string input;  ///< "V:<joint>" or "T<k>"
  Excitation excitation;
};

struct ExcitationSet {
  int number = 0;  ///< 1-based, file order
  std::string name, group;
  std::vector<InputExcitation> inputs;
  std::vector<JointTarget> targets;  ///< the SR joint servo's set points (tracking tests)
  /// Arm excitation frequency, rad/s, for picking a low- and a high-frequency set (0: none).
  double omega = 0.0;
};

/// Reads a sets file. `inputs` are the SR's input names and `joints` its driven joints: a set
/// that names another, or both excites and targets one joint, is a ConfigError naming file,
/// line and key, raised before anything runs. A FILE.lua generates the sets (io's generateSets,
/// docs/scripting.md) with `seed`.
std::vector<ExcitationSet> loadExcitationSets(const std::filesystem::path& file,
                                              std::span<const std::string> inputs,
                                              std::span<const std::string> joints, std::uint64_t seed = 1);

}  // namespace freefloat
