#pragma once
// What the campaign commands write, for the CLI tests: the shipped campaign file, its
// summary.json, and the files each command must leave in its output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "command_runner.hpp"

namespace freefloat::test {

inline std::string campaign() {
  return std::string(FREEFLOAT_SOURCE_DIR) + "/experiments/planar_campaign.yaml";
}

inline nlohmann::json summary(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

/// `campaign planar --only 1,33,49`: tables, summary, figures and their data; no .partial.
inline void expectCampaignFiles(const std::filesystem::path& dir) {
  for (const char* f :
       {"sets.csv", "table_hil.md", "table_ff.md", "table_ff2.md", "summary.md", "summary.json",
        "figures/fig4_1_hil_errors_low.svg", "figures/fig4_2_ff_errors_low.svg",
        "figures/fig4_3_ff_errors_high.svg", "figures/fig4_4_momentum_low.svg",
        "figures/fig4_5_trajectory_histograms.svg", "figures/fig4_6_momentum_histograms.svg",
        "figures/set1_series.csv", "figures/set49_series.csv", "figures/fig4_1_hil_errors_low.gp"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.string() + ".partial"));
  // sets.csv: a header and one row per set and compared scenario.
  std::ifstream sets(dir / "sets.csv");
  std::string header;
  std::getline(sets, header);
  EXPECT_EQ(header,
            "set,name,group,scenario,dpx[kg.m/s],dpy[kg.m/s],dhz[kg.m^2/s],dr[m],dpsi[rad],dtheta[rad]");
  // The sets keep their own numbers (not renumbered 1-3), five compared runs each.
  std::vector<int> numbers;
  for (std::string line; std::getline(sets, line);)
    numbers.push_back(std::stoi(line.substr(0, line.find(','))));
  const std::vector<int> expected{1, 1, 1, 1, 1, 33, 33, 33, 33, 33, 49, 49, 49, 49, 49};
  EXPECT_EQ(numbers, expected);
}

/// `campaign planar-lab`: its table, summary, series per run and figure.
inline void expectLabFiles(const std::filesystem::path& dir) {
  for (const char* f : {"lab.md", "lab.json", "lab_figure.gp", "lab_figure.svg", "lab_series_1.csv",
                        "lab_series_2.csv", "lab_series_3.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

/// Runs `campaign planar-lab` on the shipped lab file with `options` into `dir` (emptied first),
/// checks that it succeeded and wrote every file, and returns its lab.json.
inline nlohmann::json runLab(const std::filesystem::path& dir, const std::string& options) {
  std::filesystem::remove_all(dir);
  const CommandResult r = runFreefloat("campaign planar-lab --lab " + std::string(FREEFLOAT_SOURCE_DIR) +
                                       "/experiments/planar_lab.yaml " + options + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("thesis hardware, pure FF"), std::string::npos) << r.out;
  expectLabFiles(dir);
  std::ifstream in(dir / "lab.json");
  return r.status == 0 ? nlohmann::json::parse(in) : nlohmann::json::object();
}

}  // namespace freefloat::test
