#pragma once
// The freefloat command line: one function per command, each returning the exit status.
#include <span>
#include <string>

namespace freefloat::apps {

/// Exit statuses shared by every command.
enum ExitStatus : int { kOk = 0, kFailure = 1, kUsage = 2 };

int evalCommand(std::span<const std::string> args);
int runScenarioCommand(std::span<const std::string> args);
int validateCommand(std::span<const std::string> args);
int exportUrdfCommand(std::span<const std::string> args);
int campaignCommand(std::span<const std::string> args);
int stationCommand(std::span<const std::string> args);

}  // namespace freefloat::apps
