// libFuzzer target: arbitrary bytes as a command line. The first byte picks the parser (eval,
// run, validate, export-urdf, one of the campaigns, montecarlo or merge), the rest is split into arguments at
// newlines. Parsing only: nothing is loaded or run. A UsageError (or any std::exception) is a
// rejection, as it should be; a crash, a sanitizer report, a leak or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace {

void parse(std::uint8_t which, std::vector<std::string>& args) {
  using namespace freefloat::apps;
  switch (which % 9U) {
    case 0:
      (void)parseEvalArguments(args);
      break;
    case 1:
      (void)parseScenarioArguments(args, ScenarioCommand::Run);
      break;
    case 2:
      (void)parseScenarioArguments(args, ScenarioCommand::Validate);
      break;
    case 3:
      (void)parseScenarioArguments(args, ScenarioCommand::ExportUrdf);
      break;
    case 7: {
      ArgumentCursor cursor(args);
      (void)parseMonteCarloArguments(cursor);
      break;
    }
    case 8: {
      ArgumentCursor cursor(args);
      (void)parseMergeArguments(cursor);
      break;
    }
    default: {
      static const char* const kCampaigns[] = {"planar", "planar-lab", "spatial"};
      ArgumentCursor cursor(args);
      (void)parseCampaignArguments(cursor, kCampaigns[which % 9U - 4U]);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::string> args(1);
  for (std::size_t k = 1; k < size; ++k) {
    if (data[k] == '\n')
      args.emplace_back();
    else
      args.back() += static_cast<char>(data[k]);
  }
  try {
    parse(data[0], args);
  } catch (const std::exception&) {
    // UsageError and what the parsers' helpers throw: expected rejections with their messages.
  }
  return 0;
}
