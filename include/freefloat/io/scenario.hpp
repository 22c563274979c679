#pragma once
// A scenario file (YAML): the plant (a URDF plus drives, thrusters and sensor by joint name),
// inputs with saturation and excitation, the initial state, the simulation's timing and
// integrator, what to log, and how bodies are drawn. docs/scenario.md lists every key.
#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/plant/plant.hpp"

namespace freefloat {

/// An input's excitation: u(t) = offset + amplitude sin(2π f t + phase) (sine), value for
/// t ≥ time else initial (step), or value (constant).
struct Excitation {
  enum class Kind { Constant, Sine, Step };
  Kind kind = Kind::Constant;
  double value = 0.0, amplitude = 0.0, frequency = 0.0, phase = 0.0, offset = 0.0, time = 0.0, initial = 0.0;
  [[nodiscard]] double at(double t) const;
};

/// One plant input (u order): its saturation and excitation.
struct InputSpec {
  std::string name;  ///< "V:<joint>" or "T<k>"
  double min = -std::numeric_limits<double>::infinity(), max = std::numeric_limits<double>::infinity();
  Excitation excitation;
};

struct SimulationSpec {
  double duration = 1.0;         ///< s
  double control_period = 1e-3;  ///< s: inputs held, instruments sampled
  IntegratorOptions integrator{.kind = IntegratorKind::Rosenbrock2, .step = 1e-3};
};

struct LogSpec {
  std::string file;                  ///< empty: no log unless the command line asks
  double period = 1e-3;              ///< s, a multiple of the control period
  std::vector<std::string> signals;  ///< property globs (docs/properties.md)
};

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
  std::filesystem::path urdf;  ///< the plant's URDF, resolved
  RootJoint root = RootJoint::Fixed;
  PlantDescription plant;
  std::vector<InputSpec> inputs;     ///< one per plant input, in u order
  VectorX q0, v0;                    ///< initial state
  std::vector<std::string> wrapped;  ///< 1-DOF revolute coordinates reported in [−π, π)
  SimulationSpec simulation;
  LogSpec log;
  std::vector<VisualSpec> visuals;
  std::string controller = "none";
};

/// Loads SCENARIO.yaml with its includes, then applies each "key.path=value" override in
/// order, then checks and interprets everything. Throws ConfigError ("FILE:LINE:COL: key:
/// problem; expected WHAT"), or UrdfError for the URDF it names.
Scenario loadScenario(const std::filesystem::path& path, std::span<const std::string> overrides = {});

/// The same for text; includes and relative paths resolve against `base_dir`.
Scenario loadScenarioString(const std::string& text, const std::string& source,
                            const std::filesystem::path& base_dir,
                            std::span<const std::string> overrides = {});

/// Interprets an already merged tree (what the two above do after loading).
Scenario interpretScenario(const ConfigNode& root, const std::filesystem::path& file);

}  // namespace freefloat
