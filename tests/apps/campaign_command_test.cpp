// `freefloat campaign` as a user runs it: every file a short run writes, the spatial summary,
// a bad sets file stopped before anything runs, usage errors. The physics of the planar
// campaign and the lab run: campaign_long_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "campaign_files.hpp"
#include "command_runner.hpp"

namespace freefloat {
namespace {

using test::campaign;
using test::CommandResult;
using test::expectCampaignFiles;
using test::expectSummaryMatchesSets;
using test::fileText;
using test::runFreefloat;
using test::summary;
using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// What a campaign writes, from a run short enough for the sanitizer builds (the physics of
// the same commands is in campaign_long_test.cpp, labelled long).
TEST(CampaignCommand, ReducedCampaignWritesEveryFile) {
  const fs::path a = fs::temp_directory_path() / "freefloat_campaign_files";
  fs::remove_all(a);
  // A low-frequency arm set, a thruster set, a servo test; every run of each.
  const CommandResult r = runFreefloat("campaign planar --campaign " + campaign() +
                                       " --only 1,33,49 --set duration=0.2 --jobs 2 --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("HIL-ASR-MT, average"));
  expectCampaignFiles(a);
  EXPECT_EQ(summary(a)["sets"], 3);
  expectSummaryMatchesSets(a);
  fs::remove_all(a);
}

// FF2-ASR, the campaign's best, is drawn where the controllers are compared: its columns in
// the series and the histograms' bins, its traces in the error figures and the histograms.
// --figures pdf draws PDF (pdfcairo) instead of SVG.
TEST(CampaignCommand, FiguresCompareFf2AndComeAsPdf) {
  const fs::path a = fs::temp_directory_path() / "freefloat_campaign_pdf";
  fs::remove_all(a);
  const CommandResult r =
      runFreefloat("campaign planar --campaign " + campaign() +
                   " --only 1,33 --set duration=0.2 --figures pdf --quiet --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path f = a / "figures";
  for (const char* name :
       {"fig4_1_hil_errors_low", "fig4_2_ff_errors_low", "fig4_3_ff_errors_high", "fig4_4_momentum_low",
        "fig4_5_trajectory_histograms", "fig4_6_momentum_histograms"}) {
    EXPECT_EQ(fileText(f / (std::string(name) + ".pdf")).substr(0, 5), "%PDF-") << name;
    EXPECT_FALSE(fs::exists(f / (std::string(name) + ".svg"))) << name;
  }
  const std::string series = fileText(f / "set1_series.csv");
  EXPECT_THAT(series.substr(0, series.find('\n')), HasSubstr(",/FF2-ASR/dx[m],/FF2-ASR/dy[m]"));
  EXPECT_THAT(fileText(f / "hist_dr.csv"), HasSubstr(",FF2-ASR[1]"));
  for (const char* script : {"fig4_2_ff_errors_low.gp", "fig4_3_ff_errors_high.gp", "fig4_4_momentum_low.gp",
                             "fig4_5_trajectory_histograms.gp", "fig4_6_momentum_histograms.gp"}) {
    const std::string gp = fileText(f / script);
    EXPECT_THAT(gp, HasSubstr("title 'FF2-ASR'")) << script;
    EXPECT_THAT(gp, HasSubstr("title 'HIL-ASR-MT'")) << script;
    // Every panel's plot area at the same screen edges.
    EXPECT_THAT(gp, HasSubstr("set lmargin at screen 0.11\nset rmargin at screen 0.98")) << script;
  }
  EXPECT_THAT(fileText(f / "fig4_1_hil_errors_low.gp"), Not(HasSubstr("FF2-ASR")));
  fs::remove_all(a);
}

TEST(CampaignCommand, TheFiguresFormatIsSvgPdfOrBoth) {
  for (const char* campaign_name : {"planar", "planar-lab", "spatial"}) {
    const CommandResult png = runFreefloat(std::string("campaign ") + campaign_name + " --figures png");
    EXPECT_EQ(png.status, 2) << campaign_name;
    EXPECT_THAT(png.out, HasSubstr("--figures: expected svg, pdf or both, got 'png'")) << campaign_name;
    EXPECT_EQ(runFreefloat(std::string("campaign ") + campaign_name + " --figures").status, 2)
        << campaign_name;
    EXPECT_THAT(runFreefloat(std::string("campaign ") + campaign_name + " --help").out,
                HasSubstr("--figures FORMAT       svg (default), pdf or both"))
        << campaign_name;
  }
  EXPECT_EQ(runFreefloat("campaign spatial --figures SVG").status, 2);  // the names as written
}

TEST(CampaignCommand, LabRunWritesItsTableSeriesAndFigure) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_lab_files";
  const nlohmann::json j = test::runLab(dir, "--set duration=0.5 --figures both");
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["duration"], 0.5);
  EXPECT_EQ(fileText(dir / "lab_figure.pdf").substr(0, 5), "%PDF-");
  // The figure draws its own data: 50-odd rows a run are fewer than it can show, so every row as
  // logged (long runs' envelopes: MinMaxEnvelope's tests), with the CoM's drift beside them.
  for (const char* k : {"1", "2", "3"}) {
    const std::string series = fileText(dir / (std::string("lab_series_") + k + ".csv")),
                      figure = fileText(dir / (std::string("lab_figure_") + k + ".csv"));
    EXPECT_GT(std::count(series.begin(), series.end(), '\n'), 50) << k;
    EXPECT_EQ(std::count(figure.begin(), figure.end(), '\n'), std::count(series.begin(), series.end(), '\n'))
        << k;
    EXPECT_EQ(figure.substr(0, figure.find('\n')),
              "time[s],fx[N],fy[N],tz[N.m],com_x[m],com_y[m],com_speed[m/s],com_drift[m]");
  }
  EXPECT_THAT(fileText(dir / "lab_figure.gp"), HasSubstr("'lab_figure_1.csv' using 1:($8 > 1e-4"));
  fs::remove_all(dir);
}

TEST(CampaignCommand, ASetsSeedIsAWholeNumber) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_bad_seed";
  fs::remove_all(dir);
  const CommandResult r = runFreefloat("campaign planar --campaign " + campaign() +
                                       " --set sets_seed=1.5 --no-figures --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("sets_seed: is not a whole number; expected a seed: an integer >= 0"));
  EXPECT_FALSE(fs::exists(dir)) << "nothing written";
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

// msr2 (HIL-ASR-MT2's model error) is checked at its key, file and line, before anything runs:
// a model error, not another robot (scales in (0, 2], CoM offsets within 5 cm).
TEST(CampaignCommand, ABadMsr2IsRefusedAtItsKey) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_bad_msr2";
  const fs::path file = fs::temp_directory_path() / "freefloat_bad_msr2.yaml";
  std::string text = fileText(campaign());
  const std::string source = FREEFLOAT_SOURCE_DIR;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"../models/", source + "/models/"},
        {"sets: planar_sets.yaml", "sets: " + source + "/experiments/planar_sets.yaml"}})
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  const int line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("  sr_link2: "), '\n'));
  const auto expectError = [&](const std::string& from, const std::string& to, const std::string& message) {
    std::string bad = text;
    bad.replace(bad.find(from), from.size(), to);
    std::ofstream(file) << bad;
    fs::remove_all(dir);
    const CommandResult r =
        runFreefloat("campaign planar --campaign " + file.string() + " --no-figures --out " + dir.string());
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_THAT(r.out, HasSubstr(message)) << to;
    EXPECT_FALSE(fs::exists(dir)) << "nothing written";
  };
  const std::string at = "freefloat_bad_msr2.yaml:" + std::to_string(line) + ":";
  expectError("sr_link2:      {mass: 0.96", "sr_link2:      {mass: -0.96", at);
  expectError("sr_link2:      {mass: 0.96", "sr_link2:      {mass: -0.96", "msr2.sr_link2.mass: -0.96");
  expectError("sr_link2:      {mass: 0.96", "sr_link2:      {mass: 2.5",
              "is out of range; expected a value (0, 2]");
  expectError("inertia: 1.18}", "inertia: 0}", "msr2.sr_link2.inertia: 0");
  expectError("com: [-0.003, 0.002, 0]", "com: [-0.3, 0.002, 0]",
              "msr2.sr_link2.com[0]: -0.3 m is out of range");
  expectError("com: [-0.003, 0.002, 0]", "com: [-0.003, 0.002]", "msr2.sr_link2.com: has 2 values");
  expectError("sr_link2:      {mass", "sr_link9:      {mass", "no body 'sr_link9'");
  expectError("sr_link2:      {mass", "sr_link2:      {scale: 1, mass", "msr2.sr_link2.scale: unknown key");
  fs::remove(file);
}

// The spatial campaign, shortened: every file, and summary.json's keys for both emulations.
TEST(CampaignCommand, SpatialWritesItsSummaryAndFigure) {
  const fs::path dir = fs::temp_directory_path() / "freefloat_campaign_spatial";
  fs::remove_all(dir);
  const CommandResult r =
      runFreefloat("campaign spatial --campaign " + std::string(FREEFLOAT_SOURCE_DIR) +
                   "/experiments/spatial_campaign.yaml --set duration=0.2 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("| pos_rms position (m) | "));
  EXPECT_THAT(r.out, HasSubstr(" | 2.700e-02 | "));  // the thesis beside it
  for (const char* f :
       {"sets.csv", "summary.md", "summary.json", "figures/fig4_11_series.csv",
        "figures/fig4_11_position.svg", "figures/fig4_11_euler.svg", "figures/fig4_11_joints.svg",
        "figures/fig4_11_joint_errors.svg", "figures/fig4_11_joint_errors.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* run : {"FF-TJ", "FF-OS"}) {
    for (const char* k : {"pos_rms", "euler_rms", "joint_rms", "dp_rms", "dh_rms"})
      EXPECT_GT(j[run][k].get<double>(), 0.0) << run << " " << k;
    EXPECT_EQ(j[run]["duration_s"], 0.2);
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
  // Past int's range the cast was undefined (the arguments fuzzer found --jobs 2e50).
  for (const char* jobs : {"2e50", "2.5", "5000"}) {
    const CommandResult r = runFreefloat(std::string("campaign planar --jobs ") + jobs);
    EXPECT_EQ(r.status, 2) << jobs;
    EXPECT_THAT(r.out,
                HasSubstr("--jobs: expected a whole number from 1 to 4096, got '" + std::string(jobs) + "'"));
  }
  EXPECT_EQ(runFreefloat("campaign planar --only 99 --campaign " + campaign()).status, 2);
  const CommandResult twice = runFreefloat("campaign planar --only 1,8,1 --campaign " + campaign());
  EXPECT_EQ(twice.status, 2);
  EXPECT_THAT(twice.out, HasSubstr("--only: set 1 is named twice in 1,8,1"));
  EXPECT_EQ(runFreefloat("campaign planar --only 1,2, --campaign " + campaign()).status, 2);
  // A malformed --set is a bad command line, found before the file is read.
  const CommandResult set = runFreefloat("campaign planar --set duration --campaign " + campaign());
  EXPECT_EQ(set.status, 2);
  EXPECT_THAT(set.out, HasSubstr("--set duration: not an assignment"));
  EXPECT_EQ(runFreefloat("campaign spatial --set 'a..b=1'").status, 2);
  const CommandResult help = runFreefloat("campaign --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("Usage: freefloat campaign planar"));
  EXPECT_THAT(help.out, HasSubstr("freefloat campaign spatial"));
  // Each campaign's help lists the options it takes, and only those.
  const CommandResult spatial = runFreefloat("campaign spatial --help");
  EXPECT_EQ(spatial.status, 0);
  EXPECT_THAT(spatial.out, HasSubstr("Usage: freefloat campaign spatial [OPTIONS]"));
  EXPECT_THAT(spatial.out, HasSubstr("--campaign FILE"));
  EXPECT_THAT(spatial.out, Not(HasSubstr("--only")));
  EXPECT_THAT(spatial.out, Not(HasSubstr("--sets")));
  const CommandResult only = runFreefloat("campaign spatial --only 1");
  EXPECT_EQ(only.status, 2);
  EXPECT_THAT(only.out, HasSubstr("unknown option '--only' (see freefloat campaign spatial --help)"));
  const CommandResult lab = runFreefloat("campaign planar-lab --help");
  EXPECT_THAT(lab.out, HasSubstr("--lab FILE"));
  EXPECT_THAT(lab.out, Not(HasSubstr("--campaign FILE")));
  EXPECT_THAT(runFreefloat("campaign planar --help").out, HasSubstr("--only LIST"));
}

}  // namespace
}  // namespace freefloat
