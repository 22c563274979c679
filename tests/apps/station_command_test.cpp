// `freefloat station`, run as a user runs it: its summary, its exit status, its errors, its log,
// and SIGINT as the operator's stop.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/campaign_files.hpp"
#include "apps/command_runner.hpp"

namespace freefloat::test {
namespace {

std::string station(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/stations/" + file; }

std::filesystem::path scratch(const std::string& name) {
  const auto p = std::filesystem::path(::testing::TempDir()) / ("freefloat_station_cli_" + name);
  std::filesystem::remove(p);
  std::filesystem::remove(p.string() + ".partial");
  return p;
}

TEST(StationCommand, RunsAShippedStationToItsEndAndPrintsItsSummary) {
  const auto log = scratch("planar.csv");
  const CommandResult r =
      runFreefloat("station " + station("planar_sim.yaml") +
                   " --duration 0.3 --unpaced --no-realtime --headless --json --log " + log.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ticks"], 301);
  EXPECT_EQ(j["state"], "finalized");
  EXPECT_TRUE(j["faults"].empty());
  EXPECT_EQ(j["log"]["written"], 301);
  EXPECT_EQ(j["log"]["file"], log.string());
  EXPECT_EQ(fileLines(log).size(), 302U);  // the header and every tick
}

TEST(StationCommand, TheSpatialStationRunsFfOsWithinItsLimits) {
  const CommandResult r = runFreefloat("station " + station("spatial_sim.yaml") +
                                       " --duration 0.5 --unpaced --no-realtime --headless --log " +
                                       scratch("spatial.csv").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("spatial testbed, simulated: 501 ticks, 0.500 s, finalized"), std::string::npos)
      << r.out;
}

TEST(StationCommand, ErrorsAndTheirExitStatuses) {
  EXPECT_EQ(runFreefloat("station").status, 2);
  const CommandResult option = runFreefloat("station " + station("planar_sim.yaml") + " --bogus");
  EXPECT_EQ(option.status, 2);
  EXPECT_NE(option.out.find("unknown option '--bogus'"), std::string::npos) << option.out;
  const CommandResult key = runFreefloat("station " + station("planar_sim.yaml") + " --set autostrat=true");
  EXPECT_EQ(key.status, 1);
  EXPECT_NE(key.out.find("autostrat"), std::string::npos) << key.out;
  EXPECT_NE(key.out.find("autostart"), std::string::npos) << key.out;  // did you mean
  const CommandResult missing = runFreefloat("station /nonexistent/station.yaml");
  EXPECT_EQ(missing.status, 1);
}

TEST(StationCommand, AFaultSafeStopsExitsOneAndKeepsItsLogPartial) {
  // A wrench limit the SR's own weight (Fz, 33 N) crosses at the first tick.
  const auto log = scratch("fault.csv");
  const CommandResult r = runFreefloat("station " + station("planar_sim.yaml") +
                                       " --duration 0.1 --unpaced --no-realtime --headless --set "
                                       "'limits.wrench=[15, 15, 20, 2, 2, 1]' --log " +
                                       log.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("FAULT limit_crossed at tick 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("interface wrench fz"), std::string::npos) << r.out;
  EXPECT_EQ(fileLines(log.string() + ".partial").size(), 102U);  // every tick up to the end
  EXPECT_FALSE(std::filesystem::exists(log));
}

TEST(StationCommand, SigintIsTheOperatorsStop) {
  const auto log = scratch("sigint.csv");
  const std::string out = scratch("sigint.out").string();
  // In the background, paced, until the operator stops it.
  const std::string cmd = std::string(FREEFLOAT_BINARY) + " station " + station("planar_sim.yaml") +
                          " --set 'duration=~' --no-realtime --headless --log " + log.string() + " > " + out +
                          " 2>&1 & echo $!";
  FILE* pipe = popen(cmd.c_str(), "r");  // NOLINT(bugprone-command-processor)
  ASSERT_NE(pipe, nullptr);
  std::array<char, 32> line{};
  ASSERT_NE(std::fgets(line.data(), line.size(), pipe), nullptr);
  pclose(pipe);
  const auto pid = static_cast<pid_t>(std::strtol(line.data(), nullptr, 10));
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  // It ends within a second or so: wait for its summary.
  std::string text;
  for (int k = 0; k < 100 && text.find("log ") == std::string::npos; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    text = fileText(out);
  }
  EXPECT_NE(text.find("FAULT operator_stop"), std::string::npos) << text;
  EXPECT_NE(text.find(", finalized"), std::string::npos) << text;
  // Every tick since the start, on disk: the summary's "N ticks", each a row.
  const std::size_t colon = text.find(": ");
  ASSERT_NE(colon, std::string::npos) << text;
  const long ticks = std::strtol(text.c_str() + colon + 2, nullptr, 10);
  EXPECT_GT(ticks, 0) << text;
  EXPECT_EQ(static_cast<long>(fileLines(log.string() + ".partial").size()), ticks + 1) << text;
}

}  // namespace
}  // namespace freefloat::test
