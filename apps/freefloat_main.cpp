// freefloat: the command-line entry point. Dispatches to one command per file.
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

constexpr const char* kHelp =
    R"(freefloat: emulate a free-floating environment for testing space robots on Earth

Usage: freefloat COMMAND [ARGS...]

Commands:
  run SCENARIO.yaml       Run a scenario (or a plant file, models/*.yaml): progress,
                          summary, CSV log (--set, --input, --duration, --log, --json)
  validate SCENARIO.yaml  Check a scenario file without running it
  export-urdf SCENARIO.yaml  Write the scenario's assembled plant as one URDF
  eval MODEL.urdf         Print a model's summary, or evaluate its dynamics at a state
                          (mass matrix, forward dynamics, momentum, energy; --json, --bench)
  campaign planar         The 55-set planar campaign: HIL against force feedback, tables,
                          summary.json and figures (--jobs, --out, --only, --set)
  campaign planar-lab     The planar lab run: noise, bias, latency, a tilted platform; the
                          centre of mass's drift with and without its regulators
  campaign spatial        The spatial testbed: the free SR against FF-TJ and FF-OS (Fig. 4.11)
  campaign montecarlo     N planar emulations under drawn model and lab errors: statistics,
                          CDFs; --run K, --shard I/N, --slurm (job arrays); campaign merge
  station STATION.yaml    The control station: devices on the simulated plant or hardware, a
                          real-time loop, watchdogs, limits, safe stop, lossless log

Options:
  -h, --help        Show this help; `freefloat COMMAND --help` shows a command's
  --version         Print the version

See README.md and docs/ for the model files and the physics.
)";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << kHelp;
    return args.empty() ? freefloat::apps::kUsage : freefloat::apps::kOk;
  }
  if (args[0] == "--version") {
    std::cout << "freefloat " << FREEFLOAT_VERSION << "\n";
    return freefloat::apps::kOk;
  }
  const std::span<const std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "eval") return freefloat::apps::evalCommand(rest);
  if (args[0] == "run") return freefloat::apps::runScenarioCommand(rest);
  if (args[0] == "validate") return freefloat::apps::validateCommand(rest);
  if (args[0] == "export-urdf") return freefloat::apps::exportUrdfCommand(rest);
  if (args[0] == "campaign") return freefloat::apps::campaignCommand(rest);
  if (args[0] == "station") return freefloat::apps::stationCommand(rest);
  std::cerr
      << "freefloat: unknown command '" << args[0]
      << "'; expected one of: run, validate, export-urdf, eval, campaign, station (see freefloat --help)\n";
  return freefloat::apps::kUsage;
}
