#pragma once
// What the campaign commands write, for the CLI tests: the shipped campaign file, its
// summary.json, and the files each command must leave in its output folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command_runner.hpp"

namespace freefloat::test {

/// A file's whole text, its lines, and a CSV line's cells (an empty last cell kept).
inline std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> fileLines(const std::filesystem::path& path) {
  std::vector<std::string> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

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
       {"sets.csv", "table_hil.md", "table_hil2.md", "table_ff.md", "table_ff2.md", "summary.md",
        "summary.json", "figures/fig4_1_hil_errors_low.svg", "figures/fig4_2_ff_errors_low.svg",
        "figures/fig4_3_ff_errors_high.svg", "figures/fig4_4_momentum_low.svg",
        "figures/fig4_5_trajectory_histograms.svg", "figures/fig4_6_momentum_histograms.svg",
        "figures/set1_series.csv", "figures/set49_series.csv", "figures/fig4_1_hil_errors_low.gp"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.string() + ".partial"));
  // sets.csv: a header and one row per set and compared scenario.
  std::ifstream sets(dir / "sets.csv");
  std::string header;
  std::getline(sets, header);
  EXPECT_EQ(
      header,
      "set,name,group,scenario,dpx[kg.m/s],dpy[kg.m/s],dhz[kg.m^2/s],dr[m],dpsi[rad],dtheta[rad],"
      "dr_frac[1],dpsi_frac[1],dtheta_frac[1],energy_net[J],energy_abs[J],added_mass[kg],added_mass_frac[1]");
  // The sets keep their own numbers (not renumbered 1-3), six compared runs each.
  std::vector<int> numbers;
  for (std::string line; std::getline(sets, line);)
    numbers.push_back(std::stoi(line.substr(0, line.find(','))));
  const std::vector<int> expected{1, 1, 1, 1, 1, 1, 33, 33, 33, 33, 33, 33, 49, 49, 49, 49, 49, 49};
  EXPECT_EQ(numbers, expected);
}

/// summary.json agrees with sets.csv: each run's mean and sample standard deviation over the
/// sets are those of its rows, and reduction_pct is 100 (1 − FF-ASR / HIL-ASR-MT) of the means
/// (mt2_reduction_pct the same against HIL-ASR-MT2). The emulation-quality columns are empty
/// where undefined (a free run's energy): their means are over the rows that have them, and
/// summary.json says how many (`sets`), with no mean when none.
/// sets.csv has nine significant digits, so each value is off by at most 5e-9 of itself; their
/// mean by as much of the mean, their sample spread by at most √(n/(n−1)) 5e-9 of the largest
/// value: 1e-8 covers both.
inline void expectSummaryMatchesSets(const std::filesystem::path& dir) {
  std::ifstream sets(dir / "sets.csv");
  std::string line;
  std::getline(sets, line);  // the header
  std::map<std::string, std::vector<std::array<double, 6>>> rows;
  std::map<std::string, std::array<std::vector<double>, 7>> quality;
  while (std::getline(sets, line)) {
    std::stringstream in(line);
    std::string set, name, group, run, cell;
    std::getline(in, set, ',');
    std::getline(in, name, ',');
    std::getline(in, group, ',');
    std::getline(in, run, ',');
    std::array<double, 6> v{};
    for (double& x : v) {
      std::getline(in, cell, ',');
      x = std::stod(cell);
    }
    rows[run].push_back(v);
    for (std::size_t q = 0; q < 7; ++q) {
      cell.clear();
      std::getline(in, cell, ',');
      EXPECT_EQ(cell.find_first_of("naif"), std::string::npos) << line;  // no nan, inf
      if (!cell.empty()) quality[run][q].push_back(std::stod(cell));
    }
  }
  const nlohmann::json j = summary(dir);
  ASSERT_EQ(rows.size(), 6U);
  const std::array<const char*, 7> quality_keys{"dr_frac",    "dpsi_frac",  "dtheta_frac",    "energy_net",
                                                "energy_abs", "added_mass", "added_mass_frac"};
  for (const auto& [run, columns] : quality)
    for (std::size_t q = 0; q < 7; ++q) {
      const auto& v = columns[q];
      const auto& e = j[run][quality_keys[q]];
      ASSERT_EQ(e["sets"].get<std::size_t>(), v.size()) << run << " " << quality_keys[q];
      if (v.empty()) {
        EXPECT_FALSE(e.contains("mean")) << run << " " << quality_keys[q];
        continue;
      }
      double mean = 0.0, scale = 0.0;
      for (double x : v) mean += x / static_cast<double>(v.size()), scale = std::max(scale, std::abs(x));
      EXPECT_NEAR(e["mean"].get<double>(), mean, 1e-8 * scale) << run << " " << quality_keys[q];
    }
  const std::array<const char*, 6> keys{"dpx", "dpy", "dhz", "dr", "dpsi", "dtheta"};
  for (const auto& [run, values] : rows) {
    const auto n = static_cast<double>(values.size());
    ASSERT_EQ(j["sets"].get<double>(), n) << run;
    for (std::size_t q = 0; q < keys.size(); ++q) {
      double mean = 0.0, scale = 0.0, var = 0.0;
      for (const auto& v : values) mean += v[q] / n, scale = std::max(scale, std::abs(v[q]));
      for (const auto& v : values) var += (v[q] - mean) * (v[q] - mean) / (n - 1.0);
      EXPECT_NEAR(j[run][keys[q]]["mean"].get<double>(), mean, 1e-8 * std::abs(mean))
          << run << " " << keys[q];
      EXPECT_NEAR(j[run][keys[q]]["std"].get<double>(), std::sqrt(var), 1e-8 * scale)
          << run << " " << keys[q];
    }
  }
  for (const char* key : keys) {
    const double hil = j["HIL-ASR-MT"][key]["mean"].get<double>(),
                 ff = j["FF-ASR"][key]["mean"].get<double>();
    EXPECT_NEAR(j["reduction_pct"][key].get<double>(), 100.0 * (1.0 - ff / hil), 1e-9) << key;
    const double hil2 = j["HIL-ASR-MT2"][key]["mean"].get<double>();
    EXPECT_NEAR(j["mt2_reduction_pct"][key].get<double>(), 100.0 * (1.0 - ff / hil2), 1e-9) << key;
  }
}

/// `campaign planar-lab`: its table, summary, series per run, and the figure with its data.
inline void expectLabFiles(const std::filesystem::path& dir) {
  for (const char* f :
       {"lab.md", "lab.json", "lab_figure.gp", "lab_figure.svg", "lab_series_1.csv", "lab_series_2.csv",
        "lab_series_3.csv", "lab_figure_1.csv", "lab_figure_2.csv", "lab_figure_3.csv"})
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
