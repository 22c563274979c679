// A scenario's script: each hook at its point of the tick, properties by handle, excitations,
// input commands, its own logged signals, a stop with a reason, and errors that stop the run
// cleanly with FILE.lua:LINE and the log up to the tick before.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "script_fixture.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The run's error: its message and time.
std::string runError(Simulation& sim) {
  try {
    (void)sim.run();
  } catch (const CallbackError& e) {
    return std::string(e.what()) + " @ " + std::to_string(e.time());
  }
  return "";
}

// The value of `column` in a CSV row.
double cell(const std::vector<std::string>& rows, std::size_t row, const std::string& column) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
    return cells;
  };
  const auto header = split(rows[0]);
  const auto k = std::find(header.begin(), header.end(), column) - header.begin();
  return std::stod(split(rows[row]).at(static_cast<std::size_t>(k)));
}

using ScenarioScriptTest = test::ScriptRun;

TEST_F(ScenarioScriptTest, HooksRunOnceAtStartEveryTickAndOnceAtTheEnd) {
  write("hooks.lua", R"(
local ff = freefloat
local started, ticks, last, completed = ff.signal("started"), ff.signal("ticks"), ff.signal("last", "s"), ff.signal("completed")
local time = ff.property("/time")
local n = 0
function on_start() ff.set(started, ff.get(started) + 1) end
function on_tick(t)
  assert(ff.get(started) == 1, "on_start before the first tick")
  assert(ff.get(time) == t, "the tree holds this tick's time")
  n = n + 1
  ff.set(ticks, n)
  ff.set(last, t)
end
function on_stop(reason) if reason == "completed" then ff.set(completed, 1) end end
)");
  const Scenario s = scenario("script: hooks.lua\n", 0.01, "[/time, /u/**, /script/**]");
  const auto sim = simulation(s);
  const RunSummary summary = sim->run();
  EXPECT_FALSE(summary.stop_reason);
  EXPECT_EQ(value(*sim, "/script/started"), 1.0);
  EXPECT_EQ(value(*sim, "/script/ticks"), 11.0);  // t = 0, 0.001, ..., 0.01
  EXPECT_DOUBLE_EQ(value(*sim, "/script/last"), 0.01);
  EXPECT_EQ(value(*sim, "/script/completed"), 1.0);
  // Its signals are logged like any other, with their units.
  const auto rows = lines(log());
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_THAT(rows[0], HasSubstr("/script/ticks,"));
  EXPECT_THAT(rows[0], HasSubstr("/script/last[s]"));
}

TEST_F(ScenarioScriptTest, ExcitationsAndWritesCommandInputsThisTick) {
  write("inputs.lua", R"(
local ff = freefloat
ff.excitation("V:sr_joint1", function(t) return 300 * t end)   -- V: past the 12 V saturation at 0.04 s
local j2 = ff.property("/u/voltage/sr_joint2")
function on_tick(t) ff.set(j2, -1.5) end
)");
  const Scenario s = scenario("script: inputs.lua\n", 0.05);
  const auto sim = simulation(s);
  (void)sim->run();
  EXPECT_EQ(value(*sim, "/u/voltage/sr_joint1"), 12.0);  // saturated by the loop, as an excitation is
  EXPECT_EQ(value(*sim, "/u/voltage/sr_joint2"), -1.5);  // the file's sine replaced
  const auto rows = lines(log());
  EXPECT_DOUBLE_EQ(cell(rows, 4, "time[s]"), 0.003);
  EXPECT_DOUBLE_EQ(cell(rows, 4, "/u/voltage/sr_joint1[V]"), 300 * 0.003);
}

TEST_F(ScenarioScriptTest, AStopEndsTheRunAfterItsTickWithTheReason) {
  write("stop.lua", R"(
local ff = freefloat
local heard = ff.signal("heard")
function on_tick(t) if t >= 0.005 then ff.stop("enough at " .. t) end end
function on_stop(reason) if reason == "enough at 0.005" then ff.set(heard, 1) end end
)");
  const Scenario s = scenario("script: stop.lua\n");
  const auto sim = simulation(s);
  const RunSummary summary = sim->run();
  ASSERT_TRUE(summary.stop_reason);
  EXPECT_EQ(*summary.stop_reason, "enough at 0.005");
  EXPECT_DOUBLE_EQ(summary.simulated, 0.005);
  EXPECT_EQ(value(*sim, "/script/heard"), 1.0);
  EXPECT_EQ(lines(log()).size(), 7u);  // complete (not .partial): header and t = 0 .. 0.005
}

TEST_F(ScenarioScriptTest, ALuaErrorStopsTheRunAtItsLineKeepingTheLog) {
  write("bad.lua", "function on_tick(t)\n  if t > 0.0025 then\n    return nil + t\n  end\nend\n");
  const Scenario s = scenario("script: bad.lua\n");
  const auto sim = simulation(s);
  const std::string error = runError(*sim);
  EXPECT_THAT(error, HasSubstr("bad.lua:3: attempt to perform arithmetic on a nil value"));
  EXPECT_THAT(error, HasSubstr("@ 0.003"));
  EXPECT_FALSE(std::filesystem::exists(log()));
  EXPECT_EQ(lines(log().string() + ".partial").size(), 4u);  // t = 0, 0.001, 0.002: before the bad tick
}

TEST_F(ScenarioScriptTest, ARunawayTickStopsAtTheBudget) {
  write("spin.lua", "function on_tick(t)\n  while true do\n  end\nend\n");
  const Scenario s = scenario("script: spin.lua\nscript_budget: 50000\n");
  const auto sim = simulation(s);
  const std::string error = runError(*sim);
  EXPECT_THAT(error, HasSubstr("spin.lua:"));
  EXPECT_THAT(error, HasSubstr("ran past its instruction budget of 50000"));
}

TEST_F(ScenarioScriptTest, TheSandboxHoldsUnlessTheScenarioAllowsIo) {
  write("io.lua", "local f = io.open('x')\n");
  EXPECT_THROW(
      {
        try {
          (void)makeSimulation(scenario("script: io.lua\n"));
        } catch (const ScriptError& e) {
          EXPECT_THAT(e.what(), HasSubstr("io.lua:1: attempt to index a nil value (global 'io')"));
          throw;
        }
      },
      ScriptError);
  write("os.lua", "assert(type(os.clock()) == 'number')\n");
  EXPECT_NO_THROW((void)makeSimulation(scenario("script: os.lua\nscript_allow_io: true\n")));
}

TEST_F(ScenarioScriptTest, MisusesOfTheApiNameTheLine) {
  const auto errorOf = [&](const std::string& lua) -> std::string {
    write("use.lua", lua);
    try {
      const auto sim = simulation(scenario("script: use.lua\n"));
      (void)sim->run();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(
      errorOf("local h = freefloat.property('/q/rp_x')\nfunction on_tick(t) freefloat.set(h, 1) end\n"),
      HasSubstr("use.lua:2: freefloat.set: /q/rp_x is published by the run (read-only)"));
  EXPECT_THAT(
      errorOf("function on_tick(t)\n  local h = freefloat.property('/time')\nend\n"),
      HasSubstr("use.lua:2: freefloat.property('/time'): resolve paths at the top level or in on_start"));
  EXPECT_THAT(errorOf("function on_start()\n  freefloat.signal('late')\nend\n"),
              HasSubstr("use.lua:2: freefloat.signal('late'): declare signals at the top level"));
  EXPECT_THAT(errorOf("local h = freefloat.property('/q/rp_xx')\n"), HasSubstr("use.lua:1: "));
  EXPECT_THAT(errorOf("local h = freefloat.property('/q/rp_xx')\n"), HasSubstr("/q/rp_x"));  // did you mean
  EXPECT_THAT(errorOf("freefloat.excitation('V:nothing', function(t) return 0 end)\n"),
              HasSubstr("use.lua:1: freefloat.excitation: no input 'V:nothing'; expected one of V:rp_x"));
  EXPECT_THAT(errorOf("freefloat.excitation('V:rp_x', function(t) end)\n"),
              HasSubstr("use.lua:1: the excitation of V:rp_x returned a nil; expected a number"));
  EXPECT_THAT(errorOf("freefloat.get(12345)\n"), HasSubstr("use.lua:1: bad argument #1 to 'get'"));
  EXPECT_THAT(errorOf("local h = freefloat.property('/u/voltage/rp_x')\nfreefloat.set(h, 1)\n"),
              HasSubstr("use.lua:2: freefloat.set: input V:rp_x is commanded in on_tick only"));
}

TEST_F(ScenarioScriptTest, ScenarioKeysAreChecked) {
  write("ok.lua", "");
  EXPECT_THROW((void)scenario("script: missing.lua\n"), ConfigError);
  EXPECT_THROW((void)scenario("script_allow_io: true\n"), ConfigError);
  EXPECT_THROW((void)scenario("script: ok.lua\nscript_budget: 0\n"), ConfigError);
  EXPECT_THROW((void)scenario("script: ok.lua\nscript_allow_io: yes please\n"), ConfigError);
}

}  // namespace
}  // namespace freefloat
