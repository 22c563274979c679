#pragma once
// A scenario file (YAML): the plant (a URDF, or URDF parts joined at links, plus drives,
// thrusters and sensor by joint name), inputs with saturation and excitation, the initial
// state, the simulation's timing and integrator, what to log, and how bodies are drawn.
// docs/scenario.md lists every key.
#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/controller_spec.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/plant/instruments.hpp"
#include "freefloat/plant/plant.hpp"
#include "freefloat/script/scenario_script.hpp"
#include "freefloat/sim/run_spec.hpp"

namespace freefloat {

/// How a body is drawn by the viewer: a mesh file, or a primitive with its size.
struct VisualSpec {
  std::string body;
  std::string mesh;          ///< path, resolved against the file that names it; or empty
  std::string primitive;     ///< box | cylinder | sphere, when no mesh
  std::vector<double> size;  ///< box: x y z; cylinder: radius length; sphere: radius (m)
  std::array<double, 4> color{0.7, 0.7, 0.7, 1.0};
  double scale = 1.0;
};

struct Scenario {
  std::string name;
  std::filesystem::path file;  ///< where it was read from ("" for text)
  /// The plant's URDF, resolved; for a plant of `plant.parts`, their file names joined by '+'.
  std::filesystem::path urdf;
  RootJoint root = RootJoint::Fixed;
  PlantDescription plant;
  RunSpec run;  ///< inputs, initial state, timing, log
  /// What the control station reads (docs/scenario.md, `instruments`); none when absent.
  std::optional<InstrumentsDescription> instruments;
  std::vector<VisualSpec> visuals;
  /// The lab's (and the SR's) controllers (docs/scenario.md, `controller`), in file order;
  /// makeController binds each to the run. Empty when absent.
  std::vector<ControllerSpec> controllers;
  /// The scenario's Lua script (`script`, docs/scripting.md); makeSimulation attaches it.
  std::optional<ScriptSpec> script;
};

/// Loads SCENARIO.yaml with its includes, then applies each "key.path=value" override in
/// order, then checks and interprets everything. Throws ConfigError ("FILE:LINE:COL: key:
/// problem; expected WHAT"), or UrdfError for the URDF it names.
Scenario loadScenario(const std::filesystem::path& path, std::span<const std::string> overrides = {});

/// The same for text; includes and relative paths resolve against `base_dir`.
Scenario loadScenarioString(const std::string& text, const std::string& source,
                            const std::filesystem::path& base_dir,
                            std::span<const std::string> overrides = {});

/// A plant file (models/*.yaml: a `plant:` section, with includes) as a PlantDescription.
PlantDescription loadPlantFile(const std::filesystem::path& path,
                               std::span<const std::string> overrides = {});

/// Interprets an already merged tree (what the two above do after loading).
Scenario interpretScenario(const ConfigNode& root, const std::filesystem::path& file);

}  // namespace freefloat
