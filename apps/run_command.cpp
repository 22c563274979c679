// `freefloat run` and `freefloat validate`: a scenario file, checked; and run, with progress
// (on a terminal, or every 10 s to stderr), a summary, and the log it asks for.

#include <cstdio>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"
#include "freefloat/io/urdf_writer.hpp"
#include "freefloat/script/lua_controller.hpp"
#include "freefloat/sim/simulation.hpp"
#include "progress.hpp"

namespace freefloat::apps {

namespace {

constexpr const char* kRunHelp = R"(Usage: freefloat run SCENARIO.yaml [OPTIONS]

Runs a scenario (docs/scenario.md): its plant integrated over its duration with its inputs,
every signal published to the property tree (docs/properties.md), the chosen ones logged to
CSV. On a terminal it shows the simulated time, the rate and the time left; at the end it
prints a summary. A run that diverges stops naming the time and the signal (exit 1), and its
log up to there is kept as LOG.partial. So does one that crosses a limit (a joint on its end
stop, the sensor past its overload, an input held at its saturation for
simulation.saturation_time), unless simulation.on_limit is warn: then it runs on and prints a
WARNING line per limit to stderr at the end.

Options:
  --set KEY.PATH=VALUE   Override a value of the file (repeatable), e.g. --set simulation.duration=2
  --duration T           The same as --set simulation.duration=T
  --input NAME=VALUE     Hold input NAME at VALUE (V or N) for the whole run, replacing its
                         excitation (repeatable), e.g. --input V:sr_joint1=3 --input T3=1.
                         A plant file (models/*.yaml) runs as a scenario: inputs 0, 1 s
  --log FILE             Log to FILE (instead of the file's log.file)
  --json                 Print the summary as one JSON object
  --quiet                No progress (on a terminal, a line rewritten in place; otherwise
                         a line to stderr every 10 s)
  -h, --help             Show this help
)";

constexpr const char* kValidateHelp = R"(Usage: freefloat validate SCENARIO.yaml [--set KEY.PATH=VALUE]...

Checks a scenario file and everything it names (includes, URDF, joints, inputs, log signals)
without running it. Prints what the run would be; exit 0 when valid, 1 with the first error
(FILE:LINE:COLUMN: key: problem; expected WHAT) when not.
)";

constexpr const char* kExportHelp =
    R"(Usage: freefloat export-urdf SCENARIO.yaml [--set KEY.PATH=VALUE]... [--output FILE]

Writes the scenario's assembled plant (its URDF with the file's and the command line's body
overrides applied) as one URDF, with freefloat's extensions (rotors, compliance, armature).
To FILE, or to standard output. A planar or floating root is not a URDF joint: the file's
first comment says which root to load it with (--base in freefloat eval).
)";

nlohmann::json limitEventsJson(const std::vector<LimitEvent>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const LimitEvent& e : events)
    out.push_back({{"kind", toString(e.kind)},
                   {"signal", e.signal},
                   {"unit", e.unit},
                   {"limit_name", e.limit_name},
                   {"limit", e.limit},
                   {"time", e.time},
                   {"value", e.value},
                   {"worst", e.worst},
                   {"seconds", e.seconds},
                   {"message", e.summary()}});
  return out;
}

// What validate prints of them: "force feedback + CoM regulator, joint_servo", or "none".
std::string describeControllers(const Scenario& s) {
  std::string out;
  for (const ControllerSpec& spec : s.controllers) {
    std::string name = spec.kind;
    if (const auto* ff = spec.configAs<ForceFeedbackConfig>())
      name = ff->com ? "force_feedback + CoM regulator" : "force_feedback";
    if (const auto* sff = spec.configAs<SpatialForceFeedbackSpecConfig>())
      name = sff->config.law == SpatialForceFeedbackConfig::Law::OperationalSpace
                 ? "spatial_force_feedback (operational space, FF-OS)"
                 : "spatial_force_feedback (transpose Jacobian, FF-TJ)";
    if (const auto* lua = spec.configAs<LuaControllerConfig>()) name = "lua (" + lua->file.string() + ")";
    out += (out.empty() ? "" : ", ") + name;
  }
  return out.empty() ? "none" : out;
}

}  // namespace

ScenarioOptions parseScenarioArguments(std::span<const std::string> args, ScenarioCommand command) {
  const bool run = command == ScenarioCommand::Run;
  ScenarioOptions o;
  ArgumentCursor cursor(args);
  while (cursor.next()) {
    const std::string& arg = cursor.name();
    if (arg == "--set") {
      o.sets.push_back(overrideValue(cursor));
    } else if (run && arg == "--duration") {
      o.sets.push_back("simulation.duration=" + cursor.value());
    } else if (run && arg == "--input") {
      const std::string item = cursor.value();
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
        throw UsageError("--input: '" + item + "': expected NAME=VALUE, e.g. V:sr_joint1=3 or T1=0.5");
      const std::string name = item.substr(0, eq);
      (void)parseNumber("--input " + name, item.substr(eq + 1));  // a usage error before the file is read
      // Null first: the constant replaces whatever excitation the file gives the input.
      o.sets.push_back("inputs." + name + ".excitation=~");
      o.sets.push_back("inputs." + name + ".excitation.constant=" + item.substr(eq + 1));
    } else if (run && arg == "--log") {
      o.log = cursor.value();
    } else if (run && arg == "--quiet") {
      o.quiet = true;
    } else if (run && arg == "--json") {
      o.json = true;
    } else if (command == ScenarioCommand::ExportUrdf && (arg == "--output" || arg == "-o")) {
      o.output = cursor.value();
    } else if (cursor.isOption()) {
      throw UsageError(
          "unknown option '" + arg + "'; expected one of " +
          (run ? "--set, --duration, --input, --log, --json, --help"
               : (command == ScenarioCommand::ExportUrdf ? "--set, --output, --help" : "--set, --help")));
    } else if (o.file.empty()) {
      o.file = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'; expected a single SCENARIO.yaml");
    }
  }
  if (o.file.empty()) throw UsageError("expected a SCENARIO.yaml");
  return o;
}

namespace {

bool wantsHelp(std::span<const std::string> args) {
  return std::any_of(args.begin(), args.end(),
                     [](const std::string& a) { return a == "-h" || a == "--help"; });
}

}  // namespace

int validateCommand(std::span<const std::string> args) {
  if (wantsHelp(args)) {
    std::cout << kValidateHelp;
    return kOk;
  }
  return runCommand("validate", [&] {
    const ScenarioOptions o = parseScenarioArguments(args, ScenarioCommand::Validate);
    const Scenario s = loadScenario(o.file, o.sets);
    const auto run = makeSimulation(s);  // the property tree, so that log globs are checked too
    Simulation& sim = *run;
    for (const std::string& glob : s.run.log.signals)
      if (sim.properties().match(glob).empty())
        throw std::runtime_error(o.file + ": log.signals: '" + glob +
                                 "' matches no signal; see docs/properties.md");
    const Model& m = s.plant.model;
    std::cout << o.file << ": valid\n"
              << "  " << (s.name.empty() ? "(unnamed)" : s.name) << "\n"
              << "  plant " << s.urdf.filename().string() << ": nq " << m.nq() << ", nv " << m.nv() << ", "
              << s.plant.drives.size() << " drives, " << s.plant.thrusters.size() << " thrusters, "
              << (s.plant.sensor_joints.empty() ? std::string("no")
                                                : std::to_string(s.plant.sensor_joints.size()) + "-axis")
              << " sensor\n"
              << "  controller " << describeControllers(s) << "\n"
              << (s.script ? "  script " + s.script->file.string() + "\n" : std::string()) << "  run "
              << s.run.simulation.duration << " s, control period " << s.run.simulation.control_period
              << " s, " << toString(s.run.simulation.integrator.kind) << " step "
              << s.run.simulation.integrator.step << " s\n"
              << "  " << sim.properties().size() << " signals";
    if (!s.run.log.file.empty())
      std::cout << "; log " << s.run.log.file << " every " << s.run.log.period << " s";
    std::cout << "\n";
    return kOk;
  });
}

int exportUrdfCommand(std::span<const std::string> args) {
  if (wantsHelp(args)) {
    std::cout << kExportHelp;
    return kOk;
  }
  return runCommand("export-urdf", [&] {
    const ScenarioOptions o = parseScenarioArguments(args, ScenarioCommand::ExportUrdf);
    const Scenario s = loadScenario(o.file, o.sets);
    const std::string urdf = toUrdf(s.plant.model);  // all checks before anything is written
    if (!o.output) {
      std::cout << urdf;
      return kOk;
    }
    writeUrdf(s.plant.model, *o.output);
    std::cerr << "wrote " << *o.output << " (load it with --base " << toString(s.root) << ")\n";
    return kOk;
  });
}

int runScenarioCommand(std::span<const std::string> args) {
  if (wantsHelp(args)) {
    std::cout << kRunHelp;
    return kOk;
  }
  return runCommand("run", [&] {
    const ScenarioOptions o = parseScenarioArguments(args, ScenarioCommand::Run);
    const Scenario s = loadScenario(o.file, o.sets);
    const auto run = makeSimulation(s);
    Simulation& sim = *run;
    const std::string log_file = o.log ? *o.log : s.run.log.file;
    if (!log_file.empty()) sim.openLog(log_file, s.run.log.period, s.run.log.signals);
    RunSummary summary;
    try {
      ProgressLine progress("run", "simulated s", o.quiet);
      summary = sim.run([&](double t) { progress(t, s.run.simulation.duration); });
    } catch (const LimitError& e) {
      std::cerr << "freefloat run: stopped at a limit " << e.what()
                << "; simulation.on_limit: warn runs on and reports every limit crossed\n";
      if (!log_file.empty()) std::cerr << "the log up to then is kept in " << log_file << ".partial\n";
      return kFailure;
    } catch (const CallbackError& e) {
      std::cerr << "freefloat run: stopped at t = " << e.time() << " s by an error: " << e.what() << "\n";
      if (!log_file.empty()) std::cerr << "the log up to then is kept in " << log_file << ".partial\n";
      return kFailure;
    } catch (const SimulationError& e) {
      std::cerr << "freefloat run: the run diverged " << e.what() << "\n";
      if (!log_file.empty()) std::cerr << "the log up to then is kept in " << log_file << ".partial\n";
      return kFailure;
    }
    // simulation.on_limit: warn: the run is complete, but not a valid emulation where it crossed
    // (--json carries them as limit_events).
    if (!o.json)
      for (const LimitEvent& e : summary.limit_events) std::cerr << "WARNING: " << e.summary() << "\n";
    PropertyTree& tree = sim.properties();
    const auto value = [&tree](const char* path) { return tree.value(tree.resolve(path)); };
    if (o.json) {
      nlohmann::json out{{"scenario", o.file},
                         {"name", s.name},
                         {"simulated_seconds", summary.simulated},
                         {"wall_seconds", summary.wall},
                         {"realtime_factor", summary.simulated / summary.wall},
                         {"steps", summary.integrator.steps},
                         {"function_evaluations", summary.integrator.function_evaluations},
                         {"log", log_file},
                         {"log_rows", summary.log_rows},
                         {"limit_events", limitEventsJson(summary.limit_events)},
                         {"stop_reason", summary.stop_reason ? nlohmann::json(*summary.stop_reason)
                                                             : nlohmann::json(nullptr)}};
      nlohmann::json final_values = nlohmann::json::object();
      for (int k = 0; k < tree.size(); ++k) final_values[tree.path({k})] = tree.value({k});
      out["final"] = final_values;
      std::cout << out.dump(2) << "\n";
      return kOk;
    }
    std::cout << std::setprecision(6) << (s.name.empty() ? o.file : s.name) << "\n"
              << "  simulated " << summary.simulated << " s in " << summary.wall << " s wall ("
              << summary.simulated / summary.wall << " x real time), " << summary.integrator.steps
              << " steps of " << toString(s.run.simulation.integrator.kind) << "\n";
    if (summary.stop_reason) std::cout << "  stopped by the script: " << *summary.stop_reason << "\n";
    std::cout << "  SR momentum: linear (" << value("/sr/momentum/linear/x") << ", "
              << value("/sr/momentum/linear/y") << ", " << value("/sr/momentum/linear/z")
              << ") kg m/s, angular (" << value("/sr/momentum/angular/x") << ", "
              << value("/sr/momentum/angular/y") << ", " << value("/sr/momentum/angular/z") << ") kg m^2/s\n"
              << "  energy " << value("/energy/total") << " J\n";
    if (s.plant.sensor_joints.size() > 0)
      std::cout << "  sensor wrench: (" << value("/ft/wrench/fx") << ", " << value("/ft/wrench/fy") << ", "
                << value("/ft/wrench/fz") << ") N, (" << value("/ft/wrench/tx") << ", "
                << value("/ft/wrench/ty") << ", " << value("/ft/wrench/tz") << ") N m\n";
    if (!log_file.empty()) std::cout << "  log " << log_file << ": " << summary.log_rows << " rows\n";
    return kOk;
  });
}

}  // namespace freefloat::apps
