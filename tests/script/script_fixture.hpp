#pragma once
// Scenario runs with a Lua file of the test's own, on the planar testbed for a few ticks: the
// files in a fresh temporary folder, the log beside them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"

namespace freefloat::test {

class ScriptRun : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("freefloat_script_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  /// The planar testbed for `duration` s at 1 kHz with `yaml` merged over it, logging every tick
  /// of `signals` to log.csv.
  Scenario scenario(const std::string& yaml, double duration = 0.01,
                    const std::string& signals = "[/time, /u/**]") const {
    const char* source = std::getenv("FREEFLOAT_SOURCE_DIR");
    const std::filesystem::path testbed =
        std::filesystem::path(source ? source : ".") / "scenarios" / "planar_testbed.yaml";
    const std::string text =
        "include: " + testbed.string() + "\nsimulation: {duration: " + std::to_string(duration) +
        "}\nlog: {file: " + log().string() + ", period: 0.001, signals: " + signals + "}\n" + yaml;
    return loadScenarioString(text, (dir_ / "scenario.yaml").string(), dir_);
  }
  /// The scenario's run with its log open.
  std::unique_ptr<Simulation> simulation(const Scenario& s) const {
    auto sim = makeSimulation(s);
    sim->openLog(s.run.log.file, s.run.log.period, s.run.log.signals);
    return sim;
  }
  [[nodiscard]] std::filesystem::path log() const { return dir_ / "log.csv"; }
  [[nodiscard]] double value(Simulation& sim, const std::string& path) const {
    return sim.properties().value(sim.properties().resolve(path));
  }
  [[nodiscard]] std::filesystem::path dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace freefloat::test
