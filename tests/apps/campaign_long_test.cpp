// `freefloat campaign planar` and `planar-lab` as a user runs them, long enough for their
// physics: a reduced campaign (three sets, 2 s) whose results point the way the physics says,
// and the 20 s lab run whose regulators hold the centre of mass. Labelled long: the asan
// preset runs the same commands, shorter, in campaign_command_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_files.hpp"
#include "command_runner.hpp"

namespace freefloat {
namespace {

using test::campaign;
using test::CommandResult;
using test::expectCampaignFiles;
using test::expectSummaryMatchesSets;
using test::runFreefloat;
using test::summary;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

TEST(CampaignPhysics, AReducedCampaignPointsTheWayThePhysicsSays) {
  const fs::path a = fs::temp_directory_path() / "freefloat_campaign_a";
  fs::remove_all(a);
  // A low-frequency arm set, a thruster set, a servo test.
  const std::string common = "campaign planar --campaign " + campaign() + " --only 1,33,49 --set duration=2 ";
  const CommandResult r = runFreefloat(common + "--jobs 2 --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("HIL-ASR-MT, average"));
  expectCampaignFiles(a);
  std::ifstream sets(a / "sets.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(sets, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 3 * 6);
  // Momentum: the MSR scaled whole moves as the ASR does under internal torques (scaling all
  // masses keeps the momentum balance), so only an external force tells them apart. On the
  // thruster set (rows 7-12; it pushes along x only), HIL tracking AT errs ten times less in
  // p_x than tracking MT.
  const auto metric = [&](std::size_t row, int column) {
    std::stringstream in(rows[row]);
    std::string cell;
    for (int k = 0; k <= column; ++k) std::getline(in, cell, ',');
    return std::stod(cell);
  };
  EXPECT_THAT(rows[7], HasSubstr(",HIL-ASR-AT,"));
  EXPECT_THAT(rows[8], HasSubstr(",HIL-ASR-MT,"));
  EXPECT_GT(metric(8, 4), 0.0);
  EXPECT_LT(metric(7, 4), 0.1 * metric(8, 4));
  const nlohmann::json j = summary(a);
  EXPECT_EQ(j["sets"], 3);
  expectSummaryMatchesSets(a);
  // Tracking its own model's trajectory, HIL errs far less than tracking the wrong model's:
  // its error is the model error, not the controller's.
  for (const char* key : {"dr", "dpsi", "dtheta"})
    EXPECT_LT(j["HIL-ASR-AT"][key]["mean"].get<double>(), 0.1 * j["HIL-ASR-MT"][key]["mean"].get<double>())
        << key;
  // FF errs, but within bounds: the SR stays within a centimetre and a few degrees of AT; the
  // type-2 loops, without the added mass, err less than the PID in every metric.
  EXPECT_LT(j["FF-ASR"]["dr"]["mean"].get<double>(), 1e-2);
  EXPECT_LT(j["FF-ASR"]["dpsi"]["mean"].get<double>(), 5e-2);
  for (const char* key : {"dpx", "dpy", "dhz", "dr", "dpsi", "dtheta"})
    EXPECT_LT(j["FF2-ASR"][key]["mean"].get<double>(), j["FF-ASR"][key]["mean"].get<double>()) << key;
  // How good each emulation is (docs/campaign.md, "Emulation quality"): the added mass is
  // defined on the thruster set alone (set 33 pushes along x; 1 and 49 only move the SR
  // inside), for FF runs alone; FF-ASR's is the PID's 1/(g kᵢ) = 0.22 kg (to 3 % on a longer
  // run: EmulationQuality's test), FF2-ASR's far below it. Energy: every testbed run.
  EXPECT_EQ(j["FF-ASR"]["added_mass"]["sets"], 1);
  EXPECT_NEAR(j["FF-ASR"]["added_mass"]["mean"].get<double>(), 0.22, 0.03);
  EXPECT_LT(std::abs(j["FF2-ASR"]["added_mass"]["mean"].get<double>()), 0.02);
  EXPECT_EQ(j["HIL-ASR-MT"]["added_mass"]["sets"], 0);
  EXPECT_FALSE(j["HIL-ASR-MT"]["added_mass"].contains("mean"));
  for (const char* run : {"HIL-ASR-AT", "HIL-ASR-MT", "HIL-ASR-MT2", "FF-ASR", "FF-COM-ASR", "FF2-ASR"})
    EXPECT_EQ(j[run]["energy_abs"]["sets"], 3) << run;
  // That the numbers do not depend on --jobs is ParallelCampaign's (tests/experiment).
  fs::remove_all(a);
}

// The lab run (misaligned platform, noisy, biased, late sensor): force feedback alone lets
// the SR's centre of mass drift; both regulators hold it far closer.
TEST(CampaignPhysics, TheLabRunsRegulatorsHoldTheCentreOfMass) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_lab";
  const nlohmann::json j = test::runLab(dir, "");
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["duration"], 20);
  // docs/campaign.md's table of the 20 s runs is what this run prints, to the two significant
  // digits it shows (a row "| 20 s, NAME | Fx | Fy | τz | CoM speed | drift |" per variant).
  std::ifstream doc(std::string(FREEFLOAT_SOURCE_DIR) + "/docs/campaign.md");
  std::vector<std::vector<double>> documented;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("| 20 s, ", 0) != 0) continue;
    std::stringstream cells(line.substr(line.find('|', 1) + 1));
    std::vector<double> row;
    for (std::string cell; std::getline(cells, cell, '|');)
      if (cell.find_first_not_of(' ') != std::string::npos) row.push_back(std::stod(cell));
    documented.push_back(row);
  }
  ASSERT_EQ(documented.size(), 3u) << "docs/campaign.md: the 20 s rows of the lab table";
  for (std::size_t r = 0; r < 3; ++r) {
    const auto& run = j["runs"][r];
    const std::array<const char*, 5> keys{"rms_fx", "rms_fy", "rms_tz", "rms_com_speed", "com_drift_final"};
    ASSERT_EQ(documented[r].size(), keys.size()) << r;
    for (std::size_t k = 0; k < keys.size(); ++k)  // two digits: within 5 % of the value
      EXPECT_NEAR(documented[r][k], run[keys[k]].get<double>(), 0.05 * run[keys[k]].get<double>())
          << "docs/campaign.md, 20 s, " << run["name"] << ": " << keys[k];
  }
  // The leaked weight pushes pure FF onto a rail's end stop (0.16 m in y: it drifted a metre in
  // 20 s before the stops were enforced), and the report says so. No variant winds the rotary
  // axis onto its stop: the tare sees the SR at rest (docs/campaign.md), where one that overlapped
  // the arm's first motion spun the SR up by its learnt offset, to the stop in 17-19 s.
  const auto warned = [&](std::size_t run, const std::string& what) {
    for (const auto& w : j["runs"][run]["warnings"])
      if (w.get<std::string>().find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned(0, "/q/rp_y = -0.16")) << j["runs"][0]["warnings"];
  for (std::size_t r = 0; r < 3; ++r) EXPECT_FALSE(warned(r, "/q/rp_psi")) << j["runs"][r]["warnings"];
  const double pure = j["runs"][0]["com_drift_final"].get<double>();
  EXPECT_GT(pure, 0.15);
  EXPECT_LT(j["runs"][1]["com_drift_final"].get<double>(), 0.5 * pure);
  EXPECT_LT(j["runs"][2]["com_drift_final"].get<double>(), 0.5 * pure);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace freefloat
