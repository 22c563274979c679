// `freefloat simulate`: one of the shipped plants under constant inputs, integrated with the
// integrator of the user's choice; a summary (text or JSON) and an optional CSV log.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/momentum.hpp"

namespace freefloat::apps {

namespace {

constexpr const char* kHelp = R"(Usage: freefloat simulate SYSTEM [OPTIONS]

Integrates a shipped plant (models/planar_space_robot.yaml, planar_testbed.yaml,
spatial_testbed.yaml: a URDF plus its drives, thrusters and sensor; docs/plant.md) from rest at the neutral configuration, under constant inputs held at every
period (zero-order hold), and prints a summary: the run's cost, the final state, the SR's
momentum about the world origin, the energy, the sensor's wrench and the drive currents.

Systems:
  planar-sr         the planar SR floating freely (III.1), u = V:sr_wheel V:sr_joint1..4 T1..T8
  planar-testbed    the planar testbed (III.28): RP, 3-axis sensor, SR; u adds V:rp_x V:rp_y V:rp_psi
  spatial-testbed   the 19-coordinate spatial testbed (III.71), 6-axis sensor, sized drives (EST)

Options:
  --input NAME=VALUE      A constant input (repeatable): V:<joint> in volts, T<k> in newtons.
                          Unset inputs are 0
  --duration T            Simulated time, s (default 1)
  --period P              Input hold and log period, s (default 0.001)
  --integrator NAME       rk4 | dopri5 | ros2 (default ros2: stable at 1 ms with the stiff
                          sensor and friction; rk4 is the thesis's, stable below 1.7 ms here)
  --step H                Step of rk4 and ros2, first trial step of dopri5, s (default 0.001)
  --rtol R, --atol A      dopri5's tolerances (default 1e-6, 1e-9)
  --tilt r,p,y            Platform misalignment: roll, pitch, yaw in the lab, rad
  --models DIR            Directory of the shipped URDFs (default: the source tree's models/)
  --csv FILE              Log t, q, v, the sensor wrench and the drive currents every period
  --json                  Print the summary as one JSON object
  -h, --help              Show this help

A run that diverges stops with an error naming the time and the coordinate (exit 1); its
log up to then is kept as FILE.partial.
)";

struct SimulateOptions {
  std::string system;
  std::map<std::string, double> inputs;
  double duration = 1.0, period = 1e-3;
  // ROS2 by default: stable at the control period with the stiff sensor and friction zones
  // (docs/plant.md, "Integrators on the planar testbed").
  IntegratorOptions integrator{.kind = IntegratorKind::Rosenbrock2, .step = 1e-3};
  Vector3 tilt = Vector3::Zero();
  std::string models_dir = FREEFLOAT_MODELS_DIR;
  std::optional<std::string> csv;
  bool json = false;
};

SimulateOptions parseArguments(std::span<const std::string> args) {
  SimulateOptions o;
  ArgumentCursor cursor(args);
  while (cursor.next()) {
    const std::string& arg = cursor.name();
    auto value = [&cursor] { return cursor.value(); };
    auto positive = [&](const std::string& option) {
      const double x = parseNumber(option, value());
      if (!(x > 0.0)) throw UsageError(option + ": expected a number > 0");
      return x;
    };
    if (arg == "--input") {
      const std::string item = value();
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("--input: '" + item + "': expected NAME=VALUE, e.g. V:sr_joint1=3 or T1=0.5");
      o.inputs[item.substr(0, eq)] = parseNumber("--input " + item.substr(0, eq), item.substr(eq + 1));
    } else if (arg == "--duration") {
      o.duration = positive(arg);
    } else if (arg == "--period") {
      o.period = positive(arg);
    } else if (arg == "--integrator") {
      try {
        o.integrator.kind = parseIntegratorKind(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--integrator: ") + e.what());
      }
    } else if (arg == "--step") {
      o.integrator.step = positive(arg);
    } else if (arg == "--rtol") {
      o.integrator.rtol = positive(arg);
    } else if (arg == "--atol") {
      o.integrator.atol = positive(arg);
    } else if (arg == "--tilt") {
      const auto t = parseList(arg, value());
      if (t.size() != 3)
        throw UsageError("--tilt: expected 3 numbers roll,pitch,yaw, got " + std::to_string(t.size()));
      o.tilt = Vector3(t[0], t[1], t[2]);
    } else if (arg == "--models") {
      o.models_dir = value();
    } else if (arg == "--csv") {
      o.csv = value();
    } else if (arg == "--json") {
      o.json = true;
    } else if (cursor.isOption()) {
      throw UsageError("unknown option '" + arg +
                       "'; expected one of --input, --duration, --period, --integrator, --step, --rtol, "
                       "--atol, --tilt, --models, --csv, --json, --help");
    } else if (o.system.empty()) {
      o.system = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'; expected a single SYSTEM");
    }
  }
  if (o.system.empty()) throw UsageError("expected a SYSTEM: planar-sr, planar-testbed or spatial-testbed");
  return o;
}

PlantDescription shippedPlant(const SimulateOptions& o) {
  const std::string dir = o.models_dir + "/";
  PlantDescription d;
  if (o.system == "planar-sr") {
    d = loadPlantFile(dir + "planar_space_robot.yaml");
  } else if (o.system == "planar-testbed") {
    d = loadPlantFile(dir + "planar_testbed.yaml");
  } else if (o.system == "spatial-testbed") {
    d = loadPlantFile(dir + "spatial_testbed.yaml");
  } else {
    throw UsageError("unknown system '" + o.system +
                     "'; expected planar-sr, planar-testbed or spatial-testbed");
  }
  d.platform_tilt = o.tilt;
  return d;
}

VectorX inputVector(const Plant& plant, const std::map<std::string, double>& given) {
  const auto names = plant.inputNames();
  VectorX u = VectorX::Zero(plant.nu());
  for (const auto& [name, value] : given) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string valid;
      for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw UsageError("--input: no input '" + name + "' on this system; expected one of " + valid);
    }
    u[it - names.begin()] = value;
  }
  return u;
}

/// The CSV log, written to FILE.partial and renamed to FILE when the run completes.
class CsvLog {
 public:
  CsvLog(const std::string& path, const Plant& plant) : path_(path), partial_(path + ".partial") {
    out_.open(partial_);
    if (!out_) throw std::runtime_error(partial_ + ": cannot open for writing");
    const Model& m = plant.model();
    out_ << "t";
    for (int i = 1; i < m.nbodies(); ++i)
      for (int k = 0; k < m.joint(i).nq; ++k)
        out_ << ",q:" << m.joint(i).name << (m.joint(i).nq > 1 ? std::to_string(k) : "");
    for (int i = 1; i < m.nbodies(); ++i)
      for (int k = 0; k < m.joint(i).nv; ++k)
        out_ << ",v:" << m.joint(i).name << (m.joint(i).nv > 1 ? std::to_string(k) : "");
    if (plant.hasSensor()) out_ << ",Fx,Fy,Fz,Tx,Ty,Tz";
    for (const DriveSpec& d : plant.description().drives) out_ << ",i:" << d.joint;
    out_ << "\n" << std::setprecision(10);
  }
  void row(double t, const VectorX& q, const VectorX& v, const Wrench6* wrench,
           const std::vector<DriveOutput>& drives) {
    out_ << t;
    for (double x : q) out_ << ',' << x;
    for (double x : v) out_ << ',' << x;
    if (wrench)
      for (double x : *wrench) out_ << ',' << x;
    for (const DriveOutput& d : drives) out_ << ',' << d.current;
    out_ << '\n';
  }
  void complete() {
    out_.close();
    std::filesystem::rename(partial_, path_);
  }
  [[nodiscard]] const std::string& partialPath() const { return partial_; }

 private:
  std::string path_, partial_;
  std::ofstream out_;
};

nlohmann::json vectorJson(const Eigen::Ref<const VectorX>& x) {
  return nlohmann::json(std::vector<double>(x.data(), x.data() + x.size()));
}

}  // namespace

int simulateCommand(std::span<const std::string> args) {
  for (const std::string& a : args)
    if (a == "-h" || a == "--help") {
      std::cout << kHelp;
      return kOk;
    }
  return runCommand("simulate", [&] {
    const SimulateOptions o = parseArguments(args);
    Plant plant(shippedPlant(o));
    const Model& model = plant.model();
    const VectorX u = inputVector(plant, o.inputs);
    auto integrator = makeIntegrator(o.integrator);
    std::optional<CsvLog> log;
    if (o.csv) log.emplace(*o.csv, plant);
    VectorX q = model.neutralConfiguration(), v = VectorX::Zero(model.nv());
    const long periods = std::max(1L, std::lround(o.duration / o.period));
    const auto start = std::chrono::steady_clock::now();
    double t = 0.0;
    try {
      for (long n = 0; n <= periods; ++n) {
        t = static_cast<double>(n) * o.period;
        plant.setInput(u);
        if (log) {
          VectorX tau(model.nv());
          plant.driveForces(v, tau);  // the drives' state at (t, v) for the log
          const Wrench6 w = plant.hasSensor() ? plant.sensorWrench(q, v) : Wrench6::Zero();
          log->row(t, q, v, plant.hasSensor() ? &w : nullptr, plant.driveOutputs());
        }
        if (n < periods) integrator->advance(plant, t, t + o.period, q, v);
      }
    } catch (const IntegrationError& e) {
      std::cerr << "freefloat simulate: " << e.what() << "\n";
      if (log) std::cerr << "the log up to t = " << t << " s is kept in " << log->partialPath() << "\n";
      return kFailure;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (log) log->complete();

    Data data(model);
    const int sr = model.bodyId("sr_base").value_or(0);
    const Force h = momentum(model, data, q, v, sr);
    const double kinetic = kineticEnergy(model, data, q, v), potential = potentialEnergy(model, data, q);
    VectorX tau(model.nv());
    plant.driveForces(v, tau);
    const IntegratorStats& stats = integrator->stats();
    const double t_end = static_cast<double>(periods) * o.period;
    if (o.json) {
      nlohmann::json out{
          {"system", o.system},
          {"integrator", toString(o.integrator.kind)},
          {"duration", t_end},
          {"steps", stats.steps},
          {"rejected_steps", stats.rejected_steps},
          {"function_evaluations", stats.function_evaluations},
          {"wall_seconds", wall},
          {"realtime_factor", t_end / wall},
          {"inputs", plant.inputNames()},
          {"u", vectorJson(u)},
          {"q", vectorJson(q)},
          {"v", vectorJson(v)},
          {"sr_momentum", {{"linear", vectorJson(h.linear)}, {"angular", vectorJson(h.angular)}}},
          {"energy", {{"kinetic", kinetic}, {"potential", potential}}}};
      if (plant.hasSensor()) out["sensor_wrench"] = vectorJson(plant.sensorWrench(q, v));
      nlohmann::json currents = nlohmann::json::object();
      for (int k = 0; k < plant.ndrives(); ++k)
        currents[plant.description().drives[k].joint] = plant.driveOutputs()[k].current;
      out["drive_currents"] = currents;
      std::cout << out.dump(2) << "\n";
      return kOk;
    }
    std::cout << std::setprecision(6) << "system " << o.system << ": nq " << model.nq() << ", nv "
              << model.nv() << ", nu " << plant.nu() << "\n"
              << "integrator " << toString(o.integrator.kind) << ": " << stats.steps << " steps, "
              << stats.rejected_steps << " rejected, " << stats.function_evaluations
              << " evaluations of qdd\n"
              << "simulated " << t_end << " s in " << wall << " s wall (" << t_end / wall << " x real time)\n"
              << "SR momentum about the world origin: linear " << h.linear.transpose() << " kg m/s, angular "
              << h.angular.transpose() << " kg m^2/s\n"
              << "energy: kinetic " << kinetic << " J, potential " << potential << " J\n";
    if (plant.hasSensor())
      std::cout << "sensor wrench in e [Fx Fy Fz Tx Ty Tz]: " << plant.sensorWrench(q, v).transpose() << "\n";
    std::cout << "drive currents (A):";
    for (int k = 0; k < plant.ndrives(); ++k)
      std::cout << " " << plant.description().drives[k].joint << " " << plant.driveOutputs()[k].current;
    std::cout << "\n";
    if (log) std::cout << "log: " << *o.csv << " (" << periods + 1 << " rows)\n";
    return kOk;
  });
}

}  // namespace freefloat::apps
