// `freefloat station STATION.yaml`: the control station (docs/station.md) run headless, or
// under the operator console; a summary at the end.

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "freefloat/station/console.hpp"
#include "freefloat/station/station_file.hpp"

namespace freefloat::apps {

namespace {

constexpr const char* kStationHelp = R"(Usage: freefloat station STATION.yaml [OPTIONS]

Runs the control station of STATION.yaml (docs/station.md), under the operator console on a
terminal (state, faults, devices, timing, signals; keys and a command line, `?` lists them),
headless otherwise: its devices on their backends
(the simulated plant of its scenario, a Net F/T box), a fixed-rate loop at the scenario's
control period on its own thread (SCHED_FIFO and locked memory where the system permits;
otherwise a warning, and the jitter is measured all the same) that reads every device, ticks
the scenario's controllers, checks the watchdogs and soft limits and writes the actuators.
Any fault safe-stops it in the same tick (drives to zero, thrusters off) and is named on
stderr and in the log. Every tick's record goes to the log (log.file), FILE.partial until a
run ends without a fault. Headless, Ctrl-C (SIGINT) or SIGTERM is the operator's stop: a
safe stop, then the station finalizes. Exit 0 when it ran to its end without a fault, 1 otherwise.

Options:
  --set KEY.PATH=VALUE   Override a value of the station file (repeatable); scenario.KEY=VALUE
                         overrides the scenario's, e.g. --set scenario.simulation.on_limit=warn
  --duration T           The same as --set duration=T
  --log FILE             The same as --set log.file=FILE
  --autostart            Arm and start the controllers at the first tick (--set autostart=true)
  --unpaced              As fast as it goes, not in real time (--set paced=false): the sim
                         backend only; a real device streams at its own rate
  --no-realtime          Do not ask for SCHED_FIFO and mlockall (--set realtime=false)
  --console              The operator console, even when not on a terminal
  --headless             No console, even on a terminal (an unattended run: --autostart)
  --json                 Print the summary as one JSON object
  -h, --help             Show this help
)";

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onStopSignal(int signal) { g_stop_signal = signal; }

struct StationOptions {
  std::string file;
  std::vector<std::string> sets;
  bool json = false;
  std::optional<bool> console;  ///< unset: on a terminal
};

StationOptions parseStationArguments(std::span<const std::string> args) {
  StationOptions o;
  ArgumentCursor cursor(args);
  while (cursor.next()) {
    const std::string& arg = cursor.name();
    if (arg == "--set") {
      o.sets.push_back(overrideValue(cursor));
    } else if (arg == "--duration") {
      o.sets.push_back("duration=" + std::to_string(parseNumber("--duration", cursor.value())));
    } else if (arg == "--log") {
      o.sets.push_back("log.file=" + cursor.value());
    } else if (arg == "--autostart") {
      o.sets.emplace_back("autostart=true");
    } else if (arg == "--unpaced") {
      o.sets.emplace_back("paced=false");
    } else if (arg == "--no-realtime") {
      o.sets.emplace_back("realtime=false");
    } else if (arg == "--console") {
      o.console = true;
    } else if (arg == "--headless") {
      o.console = false;
    } else if (arg == "--json") {
      o.json = true;
    } else if (cursor.isOption()) {
      throw UsageError("unknown option '" + arg +
                       "'; expected one of --set, --duration, --log, --autostart, --unpaced, --no-realtime, "
                       "--console, --headless, --json, --help");
    } else if (o.file.empty()) {
      o.file = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'; expected a single STATION.yaml");
    }
  }
  if (o.file.empty()) throw UsageError("expected a STATION.yaml");
  return o;
}

double micro(double s) { return s * 1e6; }

nlohmann::json summaryJson(const station::StationSummary& s, const std::string& name) {
  nlohmann::json faults = nlohmann::json::array();
  for (const station::Fault& f : s.faults)
    faults.push_back({{"kind", station::toString(f.kind)},
                      {"device", f.device},
                      {"message", f.message},
                      {"tick", f.tick},
                      {"time", f.t}});
  nlohmann::json limits = nlohmann::json::array();
  for (const LimitEvent& e : s.plant_limits) limits.push_back(e.summary());
  return {{"station", name},
          {"ticks", s.ticks},
          {"time", s.t},
          {"state", station::toString(s.state)},
          {"faults", faults},
          {"error", s.error ? nlohmann::json(*s.error) : nlohmann::json()},
          {"lateness_us",
           {{"p50", micro(s.lateness.p50)},
            {"p99", micro(s.lateness.p99)},
            {"max", micro(s.lateness.max)},
            {"overruns", s.lateness.overruns}}},
          {"realtime",
           {{"fifo", s.realtime.fifo}, {"locked", s.realtime.locked}, {"warning", s.realtime.warning}}},
          {"log",
           {{"file", s.log.file.string()},
            {"pushed", s.log.pushed},
            {"written", s.log.written},
            {"dropped", s.log.dropped},
            {"unwritten", s.log.unwritten},
            {"error", s.log.error}}},
          {"plant_limits", limits}};
}

void printSummary(const station::StationSummary& s, const std::string& name) {
  std::printf("%s: %ld ticks, %.3f s, %s\n", name.c_str(), s.ticks, s.t, station::toString(s.state));
  for (const station::Fault& f : s.faults)
    std::printf("  FAULT %s at tick %ld (t = %.3f s): %s\n", station::toString(f.kind), f.tick, f.t,
                f.message.c_str());
  if (s.error) std::printf("  ERROR %s\n", s.error->c_str());
  std::printf("  loop lateness p50 %.0f us, p99 %.0f us, max %.0f us, %ld overruns; %s%s\n",
              micro(s.lateness.p50), micro(s.lateness.p99), micro(s.lateness.max), s.lateness.overruns,
              s.realtime.fifo ? "SCHED_FIFO" : "normal priority", s.realtime.locked ? ", memory locked" : "");
  if (!s.log.file.empty())
    std::printf("  log %s: %llu records written, %llu dropped, %llu unwritten%s%s\n", s.log.file.c_str(),
                static_cast<unsigned long long>(s.log.written),
                static_cast<unsigned long long>(s.log.dropped),
                static_cast<unsigned long long>(s.log.unwritten), s.log.error.empty() ? "" : "; ",
                s.log.error.c_str());
  for (const LimitEvent& e : s.plant_limits) std::printf("  WARNING %s\n", e.summary().c_str());
}

// The operator at the console until they leave; then the station finalizes.
station::StationSummary underConsole(station::Station& station, const std::string& name) {
  station.launch();
  station::StationConsoleTarget target(station);
  station::Console console(target, {.name = name});
  try {
    (void)console.run();
  } catch (...) {  // the terminal is restored; the station must not run on unattended
    station.post(station::OperatorCommand::kEStop);
    station.post(station::OperatorCommand::kFinalize);
    (void)station.join();
    throw;
  }
  station.post(station::OperatorCommand::kFinalize);
  return station.join();
}

// Unattended: to the end, or to SIGINT / SIGTERM, the operator's stop (safe first, then the end).
station::StationSummary headless(station::Station& station) {
  g_stop_signal = 0;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  station.launch();
  bool stopped = false;
  while (station.state() != station::StationState::kFinalized) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (g_stop_signal != 0 && !stopped) {
      station.post(station::OperatorCommand::kEStop);
      station.post(station::OperatorCommand::kFinalize);
      stopped = true;
    }
  }
  station::StationSummary s = station.join();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return s;
}

}  // namespace

int stationCommand(std::span<const std::string> args) {
  if (std::any_of(args.begin(), args.end(),
                  [](const std::string& a) { return a == "-h" || a == "--help"; })) {
    std::cout << kStationHelp;
    return kOk;
  }
  return runCommand("station", [&] {
    const StationOptions o = parseStationArguments(args);
    station::StationFile file = station::loadStation(o.file, o.sets);
    const std::string name = file.setup.name;
    station::Station station(std::move(file.setup));
    const station::StationSummary s =
        o.console.value_or(isatty(STDIN_FILENO) != 0 && isatty(STDOUT_FILENO) != 0)
            ? underConsole(station, name)
            : headless(station);
    if (!s.realtime.warning.empty())
      std::cerr << "freefloat station: warning: " << s.realtime.warning << "\n";
    if (o.json)
      std::cout << summaryJson(s, name).dump(2) << "\n";
    else
      printSummary(s, name);
    return s.faults.empty() && !s.error ? kOk : kFailure;
  });
}

}  // namespace freefloat::apps
