// Hardware in the loop without hardware: the shipped stations/planar_hil.yaml, its force path
// through the Net F/T driver from the emulated box on 127.0.0.1 (UDP, RDT records, counts, the
// drain-and-average of every tick), in real time, against `freefloat run` of its scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <thread>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"
#include "freefloat/station/station_file.hpp"
#include "log_files.hpp"
#include "station_files.hpp"

namespace freefloat::station {
namespace {

struct Log {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  }
};

Log readLog(const std::filesystem::path& file) {
  Log log;
  const std::vector<std::string> lines = test::readLines(file);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::vector<std::string> cells;
    std::stringstream in(lines[k]);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (k == 0) {
      log.header = cells;
      continue;
    }
    std::vector<double>& row = log.rows.emplace_back();
    for (const std::string& c : cells) row.push_back(std::stod(c));
  }
  return log;
}

// `freefloat run` of the HIL station's scenario (planar_lab.yaml) for 3 s, with the sensor's
// noise drawn from `seed`.
Log runScenario(const std::string& dir, int seed, const std::vector<std::string>& signals) {
  const auto log = test::scratchFile("_run" + std::to_string(seed));
  const Scenario s = loadScenario(
      dir + "/scenarios/planar_lab.yaml",
      std::vector<std::string>{"simulation.duration=3", "instruments.seed=" + std::to_string(seed)});
  const auto sim = makeSimulation(s);
  sim->openLog(log.string(), 1e-3, signals);
  sim->run();
  return readLog(log);
}

// How far two logs are apart on one signal: RMS and largest difference.
std::pair<double, double> difference(const Log& a, const Log& b, const std::string& name) {
  double d2 = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    const double d = a.rows[k][a.column(name)] - b.rows[k][b.column(name)];
    d2 += d * d;
    worst = std::max(worst, std::abs(d));
  }
  return {std::sqrt(d2 / static_cast<double>(a.rows.size())), worst};
}

TEST(Hil, TheEmulatedNetFtLoopMatchesTheSimulationWithinTheSensorsNoise) {
  const std::string dir = test::sourceDir();
  const std::vector<std::string> signals{"/ft/measured/*", "/sr/com/position/*"};
  const auto station_log = test::scratchFile("_station");
  StationFile f =
      loadStation(dir + "/stations/planar_hil.yaml",
                  std::vector<std::string>{"duration=3", "log.file=" + station_log.string(),
                                           "log.signals=[\"/ft/measured/*\", \"/sr/com/position/*\"]"});
  Station station(std::move(f.setup));
  const StationSummary s = station.run();  // paced: the box streams in real time
  ASSERT_TRUE(s.faults.empty()) << s.faults[0].message << " at tick " << s.faults[0].tick;
  EXPECT_EQ(s.ticks, 3001);
  const Log hil = readLog(s.log.file);
  // The scenario's own noise draw (seed 7), and two others: how far the sensor's noise alone
  // moves the run. The station must be as close to the run as another draw of the noise is.
  const Log run = runScenario(dir, 7, signals);
  const Log other[] = {runScenario(dir, 8, signals), runScenario(dir, 9, signals)};
  ASSERT_EQ(run.rows.size(), hil.rows.size());
  for (const char* name :
       {"/ft/measured/fx[N]", "/ft/measured/fy[N]", "/sr/com/position/x[m]", "/sr/com/position/y[m]"}) {
    const auto [rms, worst] = difference(run, hil, name);
    double noise_rms = 0.0, noise_worst = 0.0;
    for (const Log& o : other) {
      const auto [r, w] = difference(run, o, name);
      noise_rms = std::max(noise_rms, r);
      noise_worst = std::max(noise_worst, w);
    }
    std::cout << name << ": station vs run RMS " << rms << ", largest " << worst
              << "; another noise draw RMS " << noise_rms << ", largest " << noise_worst << "\n";
    // Forces: RMS over 3000 samples is a steady statistic (the draws agree within a few %).
    // Positions: a largest difference of two draws scatters by tens of %, hence 2x.
    if (std::string(name).find("/ft/") == 0)
      EXPECT_LT(rms, 1.5 * noise_rms) << name;
    else
      EXPECT_LT(worst, 2.0 * noise_worst) << name;
  }
}

}  // namespace
}  // namespace freefloat::station

namespace freefloat::station {
namespace {

using test::writeStation;

TEST(Hil, TheServoSequenceReachesTheSimulatedJointsThroughAnEmulatedDynamixelBus) {
  // Hardware in the loop through the bus: the station's goals go out as sync writes, the
  // emulated MX-28s are the simulated SR's joints (their loop drives V:JOINT), and what the
  // station reads back is the simulated joints' positions, in counts.
  const auto file = writeStation("dynamixel_hil",
                                 test::planarLabStation("autostart: true\nrealtime: false\nduration: 3\n") +
                                     test::kEmulatedDynamixelSr + R"(    kp: 100
    kd: 2
watchdogs:
  sr: {timeout: 0.5}
servo_motion:
  - {t: 0, q: [0, 0, 0, 0]}
  - {t: 1, q: [0.4, -0.3, 0.2, 0.1]}
)");
  StationFile f = loadStation(file);
  Station st(std::move(f.setup));
  st.launch();                                                  // paced: the bus runs in real time beside it
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // past the force loop's tare
  st.post(OperatorCommand::kServoSequence);
  const StationSummary s = st.join();
  ASSERT_TRUE(s.faults.empty()) << s.faults[0].message;
  const StationStatus status = st.status();
  const auto at = [&](const std::string& path) {
    return status.values[static_cast<std::size_t>(st.properties().resolve(path).index)];
  };
  // 1.6 s after the last waypoint; one count is 1.5 mrad.
  EXPECT_NEAR(at("/q/sr_joint1"), 0.4, 0.02);
  EXPECT_NEAR(at("/q/sr_joint2"), -0.3, 0.02);
  EXPECT_NEAR(at("/q/sr_joint3"), 0.2, 0.02);
  EXPECT_NEAR(at("/q/sr_joint4"), 0.1, 0.02);
}

}  // namespace
}  // namespace freefloat::station
