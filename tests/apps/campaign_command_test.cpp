// `freefloat campaign planar` as a user runs it: a reduced campaign (three sets, 2 s) writes
// every file, its results point the way the physics says, and do not depend on --jobs; a bad
// sets file stops it before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command_runner.hpp"

namespace freefloat {
namespace {

using test::CommandResult;
using test::runFreefloat;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

std::string campaign() { return std::string(FREEFLOAT_SOURCE_DIR) + "/experiments/planar_campaign.yaml"; }

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(CampaignCommand, ReducedCampaignWritesEveryFileAndPointsTheRightWay) {
  const fs::path a = fs::temp_directory_path() / "freefloat_campaign_a";
  fs::remove_all(a);
  // A low-frequency arm set, a thruster set, a servo test.
  const std::string common = "campaign planar --campaign " + campaign() + " --only 1,33,49 --set duration=2 ";
  const CommandResult r = runFreefloat(common + "--jobs 2 --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("HIL-ASR-MT, average"));
  for (const char* f :
       {"sets.csv", "table_hil.md", "table_ff.md", "table_ff2.md", "summary.md", "summary.json",
        "figures/fig4_1_hil_errors_low.svg", "figures/fig4_2_ff_errors_low.svg",
        "figures/fig4_3_ff_errors_high.svg", "figures/fig4_4_momentum_low.svg",
        "figures/fig4_5_trajectory_histograms.svg", "figures/fig4_6_momentum_histograms.svg",
        "figures/set1_series.csv", "figures/set3_series.csv", "figures/fig4_1_hil_errors_low.gp"})
    EXPECT_TRUE(fs::exists(a / f)) << f;
  EXPECT_FALSE(fs::exists(a.string() + ".partial"));
  // sets.csv: a header and one row per set and compared scenario.
  std::ifstream sets(a / "sets.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(sets, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 3 * 5);
  EXPECT_EQ(rows[0], "set,name,group,scenario,dpx,dpy,dhz,dr,dpsi,dtheta");
  // Momentum: the MSR scaled whole moves as the ASR does under internal torques (scaling all
  // masses keeps the momentum balance), so only an external force tells them apart. On the
  // thruster set (rows 6-10; it pushes along x only), HIL tracking AT errs ten times less in
  // p_x than tracking MT.
  const auto metric = [&](std::size_t row, int column) {
    std::stringstream in(rows[row]);
    std::string cell;
    for (int k = 0; k <= column; ++k) std::getline(in, cell, ',');
    return std::stod(cell);
  };
  EXPECT_THAT(rows[6], HasSubstr(",HIL-ASR-AT,"));
  EXPECT_THAT(rows[7], HasSubstr(",HIL-ASR-MT,"));
  EXPECT_GT(metric(7, 4), 0.0);
  EXPECT_LT(metric(6, 4), 0.1 * metric(7, 4));
  const nlohmann::json j = summary(a);
  EXPECT_EQ(j["sets"], 3);
  for (const char* key : {"dpx", "dpy", "dhz", "dr", "dpsi", "dtheta"}) {
    for (const char* s : {"HIL-ASR-AT", "HIL-ASR-MT", "FF-ASR", "FF-COM-ASR", "FF2-ASR"}) {
      EXPECT_GE(j[s][key]["mean"].get<double>(), 0.0) << s << " " << key;
      EXPECT_GE(j[s][key]["std"].get<double>(), 0.0) << s << " " << key;
    }
    EXPECT_TRUE(j["reduction_pct"][key].is_number()) << key;
  }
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
  // That the numbers do not depend on --jobs is ParallelCampaign's (tests/experiment).
  fs::remove_all(a);
}

TEST(CampaignCommand, ABadSetsFileIsAnErrorBeforeAnythingRuns) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_bad";
  const fs::path sets = fs::temp_directory_path() / "freefloat_bad_sets.yaml";
  const auto expectError = [&](const std::string& text, const std::string& message) {
    std::ofstream(sets) << text;
    fs::remove_all(dir);
    const CommandResult r = runFreefloat("campaign planar --campaign " + campaign() + " --sets " +
                                         sets.string() + " --no-figures --out " + dir.string());
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_THAT(r.out, HasSubstr(message)) << text;
    EXPECT_FALSE(fs::exists(dir)) << "nothing written";
  };
  expectError("sets:\n  - {name: a, inputs: {V:sr_joint9: {constant: 1}}}\n",
              "freefloat_bad_sets.yaml:2:37: sets[0].inputs.V:sr_joint9: no input 'V:sr_joint9' on the SR "
              "(did you mean 'V:sr_joint1'?)");
  expectError("sets:\n  - {name: a, inputs: {V:sr_joint1: {constant: 1}}, targets: {sr_joint1: 0.5}}\n",
              "targets joint 'sr_joint1', whose input V:sr_joint1 the set also excites");
  expectError("sets:\n  - {name: a, inputs: {T1: {sine: {amplitude: 1}}}}\n", "needs its rate once");
  expectError(
      "sets:\n  - {name: a, inputs: {T1: {constant: 1}}}\n  - {name: a, inputs: {T2: {constant: 1}}}\n",
      "repeats set name 'a'");
  expectError("sets:\n  - {name: a}\n", "excites nothing");
  expectError("sets: [\n", "freefloat_bad_sets.yaml");
  fs::remove(sets);
}

// The lab run (misaligned platform, noisy, biased, late sensor): force feedback alone lets
// the SR's centre of mass drift; both regulators hold it far closer.
TEST(CampaignCommand, LabRunWritesItsTableAndTheRegulatorsHoldTheCentreOfMass) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_lab";
  fs::remove_all(dir);
  const CommandResult r = runFreefloat("campaign planar-lab --lab " + std::string(FREEFLOAT_SOURCE_DIR) +
                                       "/experiments/planar_lab.yaml --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("thesis hardware, pure FF"));
  for (const char* f : {"lab.md", "lab.json", "lab_figure.gp", "lab_figure.svg", "lab_series_1.csv",
                        "lab_series_2.csv", "lab_series_3.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "lab.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["duration"], 20);
  for (const auto& run : j["runs"])
    for (const char* k : {"rms_fx", "rms_fy", "rms_tz", "rms_com_speed"})
      EXPECT_GT(run[k].get<double>(), 0.0) << k;
  const double pure = j["runs"][0]["com_drift_final"].get<double>();
  EXPECT_GT(pure, 0.5);  // the leaked weight has pushed it by a metre in 20 s
  EXPECT_LT(j["runs"][1]["com_drift_final"].get<double>(), 0.5 * pure);
  EXPECT_LT(j["runs"][2]["com_drift_final"].get<double>(), 0.5 * pure);
  fs::remove_all(dir);
}

// The spatial campaign, shortened: every file, and summary.json's keys for both emulations.
TEST(CampaignCommand, SpatialWritesItsSummaryAndFigure) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_spatial";
  fs::remove_all(dir);
  const CommandResult r =
      runFreefloat("campaign spatial --campaign " + std::string(FREEFLOAT_SOURCE_DIR) +
                   "/experiments/spatial_campaign.yaml --set duration=0.5 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("| pos_rms position (m) | "));
  EXPECT_THAT(r.out, HasSubstr(" | 2.700e-02 | "));  // the thesis beside it
  for (const char* f :
       {"sets.csv", "summary.md", "summary.json", "figures/fig4_11_series.csv",
        "figures/fig4_11_position.svg", "figures/fig4_11_euler.svg", "figures/fig4_11_joints.svg"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* run : {"FF-TJ", "FF-OS"}) {
    for (const char* k : {"pos_rms", "euler_rms", "joint_rms", "dp_rms", "dh_rms"})
      EXPECT_GT(j[run][k].get<double>(), 0.0) << run << " " << k;
    EXPECT_EQ(j[run]["duration_s"], 0.5);
  }
  EXPECT_GT(j["FREE"]["pos_rms"].get<double>(), 0.0);  // the free SR's own motion, for scale
  EXPECT_LT(j["FREE"]["dp_rms"].get<double>(), 1e-9);  // and its momentum, conserved
  // A bad law is reported before anything runs, naming the key.
  const CommandResult bad = runFreefloat(
      "campaign spatial --campaign " + std::string(FREEFLOAT_SOURCE_DIR) +
      "/experiments/spatial_campaign.yaml --set ff_tj.law=admittance --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.out, HasSubstr("ff_tj.law"));
  EXPECT_FALSE(fs::exists(dir / "bad"));
  fs::remove_all(dir);
}

TEST(CampaignCommand, UsageErrors) {
  EXPECT_EQ(runFreefloat("campaign orbital").status, 2);
  EXPECT_EQ(runFreefloat("campaign spatial --jobs 0").status, 2);
  EXPECT_EQ(runFreefloat("campaign planar --jobs 0").status, 2);
  EXPECT_EQ(runFreefloat("campaign planar --only 99 --campaign " + campaign()).status, 2);
  const CommandResult help = runFreefloat("campaign --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("Usage: freefloat campaign planar"));
}

}  // namespace
}  // namespace freefloat
