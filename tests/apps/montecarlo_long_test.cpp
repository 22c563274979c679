// The shipped Monte Carlo campaign (experiments/planar_montecarlo.yaml, 1000 runs of 10 s) as
// docs/montecarlo.md reports it: run 1 re-run alone prints the numbers the document quotes
// from the whole campaign (a run's draws depend on the seed and its number only). Labelled
// long: one run is five 10 s simulations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_files.hpp"
#include "command_runner.hpp"

namespace freefloat {
namespace {

namespace fs = std::filesystem;
using test::csvCells;

TEST(MonteCarloPhysics, RunOneIsTheDocumentedRunOne) {
  // The row "| run 1 (set S) | v | v | ... |" of docs/montecarlo.md: each emulation's dr and
  // dpsi, in the order its header names them ("EMU dr", "EMU dpsi").
  std::ifstream doc(std::string(FREEFLOAT_SOURCE_DIR) + "/docs/montecarlo.md");
  std::vector<std::string> names;
  std::vector<double> documented;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("| run | ", 0) == 0) {
      std::stringstream cells(line.substr(line.find('|', 1) + 1));
      for (std::string cell; std::getline(cells, cell, '|');) {
        const auto first = cell.find_first_not_of(' ');
        if (first != std::string::npos)
          names.push_back(cell.substr(first, cell.find_last_not_of(' ') - first + 1));
      }
    }
    if (line.rfind("| run 1 (set ", 0) != 0) continue;
    std::stringstream cells(line.substr(line.find('|', 1) + 1));
    for (std::string cell; std::getline(cells, cell, '|');)
      if (cell.find_first_not_of(' ') != std::string::npos) documented.push_back(std::stod(cell));
  }
  ASSERT_FALSE(documented.empty()) << "docs/montecarlo.md: the row of run 1";
  ASSERT_EQ(names.size(), documented.size()) << "docs/montecarlo.md: a value per column of run 1's row";

  const fs::path out = fs::temp_directory_path() / "freefloat_mc_run1";
  fs::remove_all(out);
  const test::CommandResult r =
      test::runFreefloat("campaign montecarlo --run 1 --quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream csv(out / "runs.csv");
  std::string header, row;
  ASSERT_TRUE(std::getline(csv, header) && std::getline(csv, row));
  const std::vector<std::string> columns = csvCells(header), values = csvCells(row);
  for (std::size_t k = 0; k < names.size(); ++k) {
    // "FF-ASR dr" is the column "FF-ASR.dr[m]".
    const std::string prefix =
        names[k].substr(0, names[k].find(' ')) + "." + names[k].substr(names[k].find(' ') + 1) + "[";
    std::size_t c = 0;
    while (c < columns.size() && columns[c].rfind(prefix, 0) != 0) ++c;
    ASSERT_LT(c, columns.size()) << names[k];
    const double v = std::stod(values[c]);
    EXPECT_NEAR(documented[k], v, 0.005 * v) << "docs/montecarlo.md, run 1, " << names[k];  // 3 digits
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace freefloat
