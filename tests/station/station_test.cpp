// The station runtime against scripted devices: one test per fault (safe stop in the tick it is
// found, asserted on the tick count; the log complete up to the stop; the fault named), the
// lifecycle's table, the operator's restart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "freefloat/station/station.hpp"
#include "log_files.hpp"

namespace freefloat::station {
namespace {

// What the scripted sensor does from which tick (-1: never).
struct SensorScript {
  long silent_from = -1;  // no new data: its age grows a tick at a time
  long stale_from = -1;   // records keep coming with the same sequence number
  long nan_at = -1;
  long range_at = -1;     // Fx = 100 N
  long errors_from = -1;  // 5 CRC failures a tick
  long status_at = -1;    // the device raises a fault bit (a servo's overload, the box's status)
};

class ScriptedSensor final : public ForceTorqueSensor {
 public:
  explicit ScriptedSensor(SensorScript s) : ForceTorqueSensor("ft"), s_(s) {}
  void read(Vector6& wrench) override {
    const long n = tick_++;
    wrench << 1.0, -0.5, 33.0, 0.01, 0.0, 0.002;
    if (n == s_.nan_at) wrench[1] = std::numeric_limits<double>::quiet_NaN();
    if (n == s_.range_at) wrench[0] = 100.0;
    const bool silent = s_.silent_from >= 0 && n >= s_.silent_from;
    health_.fresh = !silent;
    health_.age = silent ? 1e-3 * static_cast<double>(n - s_.silent_from + 1) : 0.0;
    if (!silent && !(s_.stale_from >= 0 && n >= s_.stale_from)) ++health_.sequence;
    if (s_.errors_from >= 0 && n >= s_.errors_from) health_.errors += 5;
    health_.status = s_.status_at >= 0 && n >= s_.status_at ? 0x20 : 0;
  }

 private:
  SensorScript s_;
  long tick_ = 0;
};

// One encoder that moves 1 mm a tick.
class RampEncoder final : public JointEncoders {
 public:
  RampEncoder() : JointEncoders("encoders", {"rp_x"}) {}
  void read(std::span<double> positions) override { positions[0] = 1e-3 * static_cast<double>(tick_++); }

 private:
  long tick_ = 0;
};

// Records, per tick, whether it was written ('w', with the command) or safe-stopped ('s').
class RecordingDrive final : public Drives {
 public:
  RecordingDrive() : Drives("drives", {"V:rp_x"}) {}
  void write(std::span<const double> commands) override {
    ticks.push_back('w');
    last = commands[0];
  }
  void safeStop() override {
    ticks.push_back('s');
    last = 0.0;
  }
  std::string ticks;
  double last = 0.0;
};

// Commands 2 V, or what `value` says.
class ConstantController final : public Controller {
 public:
  explicit ConstantController(const double* value) : value_(value) {}
  [[nodiscard]] std::span<const int> outputs() const override { return outputs_; }
  void reset() override {}
  void update(const Measurement& /*m*/, std::span<double> command) override { command[0] = *value_; }

 private:
  const double* value_;
  int outputs_[1] = {0};
};

struct Rig {
  RecordingDrive* drive = nullptr;
  double command = 2.0;
  std::unique_ptr<Station> station;
};

std::unique_ptr<Rig> makeRig(SensorScript script, SoftLimits limits = {}, std::string log = "",
                             bool partial = true) {
  auto rig = std::make_unique<Rig>();
  StationSetup s;
  s.name = "scripted";
  s.context.period = 1e-3;
  s.context.inputs = {"V:rp_x"};
  s.context.input_min = {-10.0};
  s.context.input_max = {10.0};
  s.context.encoders = {"rp_x"};
  s.controllers.push_back(std::make_unique<ConstantController>(&rig->command));
  s.sensor = std::make_unique<ScriptedSensor>(script);
  s.encoders.push_back(std::make_unique<RampEncoder>());
  auto drive = std::make_unique<RecordingDrive>();
  rig->drive = drive.get();
  s.actuators.push_back(std::move(drive));
  s.watchdogs["ft"] = WatchdogConfig{.timeout = 0.005,
                                     .stale_ticks = 3,
                                     .error_budget = 10,
                                     .error_window = 1.0,
                                     .range = {50, 50, 150, 5, 5, 5}};
  s.limits = std::move(limits);
  s.autostart = true;
  s.log = {.file = std::move(log), .capacity = 4096, .partial_until_close = partial};
  rig->station = std::make_unique<Station>(std::move(s));
  return rig;
}

// The drive's record: written for `k` ticks, then safe-stopped for the rest.
std::string writtenThenSafe(long k, long total) {
  return std::string(static_cast<std::size_t>(k), 'w') +
         std::string(static_cast<std::size_t>(total - k), 's');
}

struct FaultCase {
  const char* name;
  SensorScript script;
  FaultKind kind;
  long tick;  // where the safe stop must be
};

class StationFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(StationFault, SafeStopsInTheTickItIsFoundAndLogsEveryRecordUpToIt) {
  const FaultCase& c = GetParam();
  // Not scratchFile(): a parameterised test's name has a '/'.
  const std::filesystem::path log = std::filesystem::path(::testing::TempDir()) /
                                    (std::string("freefloat_station_fault_") + c.name + ".csv");
  std::filesystem::remove(log);
  std::filesystem::remove(log.string() + ".partial");
  auto rig = makeRig(c.script, {}, log.string());
  rig->station->step(100);
  EXPECT_EQ(rig->station->state(), StationState::kSafeStopped);
  EXPECT_EQ(rig->drive->ticks, writtenThenSafe(c.tick, 100));
  const StationSummary s = rig->station->finish();
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, c.kind);
  EXPECT_EQ(s.faults[0].tick, c.tick);
  EXPECT_EQ(s.faults[0].device, "ft");
  EXPECT_NE(s.faults[0].message.find("ft:"), std::string::npos) << s.faults[0].message;
  // Every tick's record, in FILE.partial (the run did not end as planned).
  EXPECT_EQ(s.log.written, 100U);
  EXPECT_EQ(s.log.file, log.string() + ".partial");
  const std::vector<std::string> lines = test::readLines(s.log.file);
  ASSERT_EQ(lines.size(), 101U);
  // The fault's tick names it in the log: /station/state 3 (safe-stopped), /station/fault 1 + kind.
  const std::string& header = lines[0];
  EXPECT_NE(header.find("/station/fault"), std::string::npos);
  const auto column = [&](const std::string& name) {
    int k = 0;
    for (std::size_t at = 0; at < header.find(name); ++at) k += header[at] == ',' ? 1 : 0;
    return k;
  };
  const auto cell = [&](long tick, int col) {
    std::string row = lines[static_cast<std::size_t>(tick) + 1];
    for (int k = 0; k < col; ++k) row = row.substr(row.find(',') + 1);
    return std::stod(row.substr(0, row.find(',')));
  };
  EXPECT_EQ(cell(c.tick, column("/station/fault")), 1.0 + static_cast<double>(c.kind));
  EXPECT_EQ(cell(c.tick, column("/station/state")), static_cast<double>(StationState::kSafeStopped));
  EXPECT_EQ(cell(c.tick - 1, column("/station/state")), static_cast<double>(StationState::kRunning));
}

// Silent: age 1 ms at tick 40, past the 5 ms timeout at 45. Stale: the sequence repeats from 30,
// the third repeat (stale_ticks 3) at 32. Errors: 5 a tick from 20, 15 > 10 at 22.
INSTANTIATE_TEST_SUITE_P(
    EachFault, StationFault,
    ::testing::Values(FaultCase{"silent", {.silent_from = 40}, FaultKind::kSensorSilent, 45},
                      FaultCase{"stale", {.stale_from = 30}, FaultKind::kStaleSequence, 32},
                      FaultCase{"nan", {.nan_at = 17}, FaultKind::kNotFinite, 17},
                      FaultCase{"range", {.range_at = 50}, FaultKind::kOutOfRange, 50},
                      FaultCase{"crc_storm", {.errors_from = 20}, FaultKind::kCommErrors, 22},
                      FaultCase{"hardware_error", {.status_at = 63}, FaultKind::kDeviceStatus, 63}),
    [](const ::testing::TestParamInfo<FaultCase>& info) { return info.param.name; });

TEST(Station, ALimitCrossedSafeStopsInItsTick) {
  // The encoder reads 1 mm a tick: past 0.05 m at tick 51.
  auto rig = makeRig({}, SoftLimits{.positions = {{.signal = "rp_x", .min = -0.05, .max = 0.05}}});
  rig->station->step(80);
  EXPECT_EQ(rig->drive->ticks, writtenThenSafe(51, 80));
  const StationSummary s = rig->station->finish();
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kLimitCrossed);
  EXPECT_EQ(s.faults[0].tick, 51);
  EXPECT_NE(s.faults[0].message.find("rp_x"), std::string::npos);
}

TEST(Station, SpeedAndEffortLimits) {
  // 1 mm a tick is 1 m/s: past 0.5 m/s at the second tick (the first has no previous one).
  auto speed = makeRig({}, SoftLimits{.speeds = {{.signal = "rp_x", .max = 0.5}}});
  speed->station->step(5);
  EXPECT_EQ(speed->drive->ticks, writtenThenSafe(1, 5));
  // The controller's command before saturation: 12 V against an effort limit of 11 V.
  auto effort = makeRig({}, SoftLimits{.efforts = {{.signal = "V:rp_x", .min = -11, .max = 11}}});
  effort->station->step(3);
  effort->command = 12.0;
  effort->station->step(3);
  EXPECT_EQ(effort->drive->ticks, writtenThenSafe(3, 6));
  EXPECT_EQ(effort->station->finish().faults.at(0).kind, FaultKind::kLimitCrossed);
}

TEST(Station, SaturatesWhatItWrites) {
  auto rig = makeRig({});
  rig->command = 25.0;
  rig->station->step(2);
  EXPECT_EQ(rig->drive->last, 10.0);
  rig->command = std::numeric_limits<double>::quiet_NaN();  // a controller's NaN is a fault
  rig->station->step(1);
  EXPECT_EQ(rig->drive->ticks, "wws");
  EXPECT_EQ(rig->station->finish().faults.at(0).kind, FaultKind::kNotFinite);
}

TEST(Station, OperatorStopAndOnlyAnExplicitResetRestarts) {
  auto rig = makeRig({});
  Station& st = *rig->station;
  st.step(10);
  st.post(OperatorCommand::kEStop);  // applied at the start of tick 10
  st.step(5);
  EXPECT_EQ(rig->drive->ticks, writtenThenSafe(10, 15));
  EXPECT_EQ(st.state(), StationState::kSafeStopped);
  st.post(OperatorCommand::kStart);  // refused: a safe stop ends only by a reset
  st.step(1);
  EXPECT_EQ(st.state(), StationState::kSafeStopped);
  EXPECT_EQ(st.status().refusal, "cannot start when safe_stopped");
  st.post(OperatorCommand::kReset);  // re-arms at the first tick every device is healthy
  st.step(1);
  EXPECT_EQ(st.state(), StationState::kArmed);
  st.post(OperatorCommand::kStart);
  st.step(2);
  EXPECT_EQ(st.state(), StationState::kRunning);
  EXPECT_EQ(rig->drive->ticks, writtenThenSafe(10, 17) + "ww");
  const StationSummary s = st.finish();
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kOperatorStop);
  EXPECT_EQ(s.faults[0].tick, 10);
}

TEST(Station, AFullDiskIsALoggerFaultAndASafeStop) {
  auto rig = makeRig({}, {}, "/dev/full", /*partial=*/false);
  Station& st = *rig->station;
  // The writer finds the disk full on its own thread (here at the header already); the loop
  // sees it at some tick, and safe-stops in that one.
  st.step(1);
  for (int k = 0; k < 2000 && st.state() == StationState::kRunning; ++k) {
    st.step(1);
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_EQ(st.state(), StationState::kSafeStopped);
  const StationSummary s = st.finish();
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kLoggerFailed);
  EXPECT_NE(s.faults[0].message.find("No space left on device"), std::string::npos) << s.faults[0].message;
  EXPECT_EQ(rig->drive->ticks, writtenThenSafe(s.faults[0].tick, s.ticks));
  // Counted, not lost: every record is written or unwritten.
  EXPECT_EQ(s.log.pushed, static_cast<std::uint64_t>(s.ticks));
  EXPECT_EQ(s.log.written + s.log.unwritten + s.log.dropped, s.log.pushed);
  EXPECT_GT(s.log.unwritten, 0U);
}

TEST(Station, ARunThatEndsAsPlannedCompletesItsLog) {
  const auto log = test::scratchFile();
  StationSetup s;
  auto rig = makeRig({}, {}, log.string());
  rig->station->step(20);
  rig->station->post(OperatorCommand::kStop);
  rig->station->post(OperatorCommand::kFinalize);
  rig->station->step(5);  // the tick that finalizes is the last
  const StationSummary summary = rig->station->finish();
  EXPECT_TRUE(summary.faults.empty());
  EXPECT_EQ(summary.ticks, 21);
  EXPECT_EQ(summary.log.file, log.string());
  EXPECT_EQ(test::readLines(log).size(), 22U);
  EXPECT_EQ(rig->drive->ticks, writtenThenSafe(20, 21));
}

TEST(Station, RefusesADeviceMapThatLeavesAnInputOrEncoderUnserved) {
  StationSetup s;
  s.context.inputs = {"V:rp_x", "T1"};
  s.context.input_min = {-1, 0};
  s.context.input_max = {1, 1};
  s.actuators.push_back(std::make_unique<RecordingDrive>());
  try {
    const Station st(std::move(s));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "station: no device commands input T1");
  }
}

TEST(Lifecycle, EveryTransitionOfTheTable) {
  using S = StationState;
  using T = Transition;
  const S states[] = {S::kConfigured, S::kArmed, S::kRunning, S::kManual, S::kSafeStopped, S::kFinalized};
  const T transitions[] = {T::kArm,    T::kDisarm, T::kStart, T::kStop,
                           T::kManual, T::kFault,  T::kReset, T::kFinalize};
  // The table, written out: from each state, where each transition leads (or nowhere).
  const std::map<std::pair<S, T>, S> allowed = {
      {{S::kConfigured, T::kArm}, S::kArmed},
      {{S::kConfigured, T::kFinalize}, S::kFinalized},
      {{S::kArmed, T::kDisarm}, S::kConfigured},
      {{S::kArmed, T::kStart}, S::kRunning},
      {{S::kArmed, T::kFault}, S::kSafeStopped},
      {{S::kArmed, T::kFinalize}, S::kFinalized},
      {{S::kArmed, T::kManual}, S::kManual},
      {{S::kManual, T::kStop}, S::kArmed},
      {{S::kManual, T::kFault}, S::kSafeStopped},
      {{S::kRunning, T::kStop}, S::kArmed},
      {{S::kRunning, T::kFault}, S::kSafeStopped},
      {{S::kSafeStopped, T::kReset}, S::kArmed},
      {{S::kSafeStopped, T::kFinalize}, S::kFinalized},
  };
  for (S s : states)
    for (T t : transitions) {
      const auto it = allowed.find({s, t});
      const std::optional<S> got = next(s, t);
      if (it == allowed.end())
        EXPECT_FALSE(got) << toString(s) << " --" << toString(t) << "--> " << toString(*got);
      else
        EXPECT_EQ(got, it->second) << toString(s) << " --" << toString(t);
    }
}

TEST(LoopClock, CountsEveryWakeUpAndOverrunsOfAWholePeriod) {
  LoopClock clock(1e-3, true);
  clock.start();
  for (long n = 0; n < 50; ++n) clock.wait(n);
  const LatenessStats s = clock.stats();
  EXPECT_EQ(s.ticks, 50);
  EXPECT_LE(s.p50, s.p99);
  EXPECT_LE(s.p99, s.max);
  // Unpaced: never waits, never late.
  LoopClock fast(1e-3, false);
  fast.start();
  for (long n = 0; n < 10; ++n) EXPECT_EQ(fast.wait(n), 0.0);
  EXPECT_EQ(fast.stats().overruns, 0);
}

}  // namespace
}  // namespace freefloat::station
