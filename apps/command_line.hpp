#pragma once
// What each command's command line says, parsed apart from running it: the commands use these,
// and so does the argument parsers' fuzz target (fuzz/arguments_fuzz.cpp). Each throws
// UsageError (exit 2) for a bad command line.
#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "arguments.hpp"
#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/spatial/fwd.hpp"

namespace freefloat::apps {

struct EvalOptions {
  std::string model_path;
  UrdfOptions loader;  ///< --base and the inertia repairs
  std::optional<std::vector<double>> q, v, tau;
  std::optional<Vector3> gravity;
  bool json = false;
  bool bench = false;
};
EvalOptions parseEvalArguments(std::span<const std::string> args);

enum class ScenarioCommand { Run, Validate, ExportUrdf };
struct ScenarioOptions {
  std::string file;
  std::vector<std::string> sets;
  std::optional<std::string> log, output;
  bool json = false;
  bool quiet = false;  ///< run: no progress line
};
ScenarioOptions parseScenarioArguments(std::span<const std::string> args, ScenarioCommand command);

// What every campaign's command line says. The file option (--campaign, or --lab for
// planar-lab) defaults to the shipped experiments/ file; planar also takes --sets and --only.
struct CampaignOptions {
  std::string file;
  std::vector<std::string> overrides;
  std::vector<int> only;
  std::string out;
  int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  ReportOptions report;
  bool help = false;
  bool quiet = false;  ///< no progress line
};
/// `campaign` is planar, planar-lab or spatial; the cursor stands after it.
CampaignOptions parseCampaignArguments(ArgumentCursor& cursor, const std::string& campaign);

}  // namespace freefloat::apps
