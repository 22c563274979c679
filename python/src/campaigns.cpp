// The campaigns from Python: loaded, run on `jobs` threads with the GIL released, and
// reported into a folder as `freefloat campaign` does (freefloat/__init__.py reads its
// summary.json or lab.json back as a dict).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/experiment/planar_lab.hpp"
#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/experiment/spatial_report.hpp"

#include "bindings.hpp"

namespace freefloat::python {

namespace {

struct CampaignRequest {
  std::string name;  ///< planar, planar-lab or spatial
  std::filesystem::path file, out;
  std::vector<std::string> overrides;
  std::vector<int> only;  ///< planar: these set numbers, each once
  int jobs = 1;
  ReportOptions report;
};

void requireGnuplot(const ReportOptions& report) {
  if (report.figures && !programAvailable(report.gnuplot))
    throw std::runtime_error("gnuplot not found (scripts/setup.sh installs it); or figures=False");
}

// `freefloat campaign planar --only`: the chosen sets keep their numbers and names; the
// figures are of the first and last.
void chooseSets(PlanarCampaign& campaign, const std::vector<int>& only) {
  if (only.empty()) return;
  std::vector<ExcitationSet> chosen;
  for (const int k : only) {
    if (k < 1 || k > static_cast<int>(campaign.sets.size()))
      throw std::invalid_argument("only: set " + std::to_string(k) +
                                  " is not in the campaign; expected 1 to " +
                                  std::to_string(campaign.sets.size()));
    for (const ExcitationSet& c : chosen)
      if (c.number == k) throw std::invalid_argument("only: set " + std::to_string(k) + " is named twice");
    chosen.push_back(campaign.sets[static_cast<std::size_t>(k - 1)]);
  }
  campaign.sets = std::move(chosen);
  campaign.figure_low = campaign.sets.front().number;
  campaign.figure_high = campaign.sets.back().number;
}

void runCampaign(const CampaignRequest& r) {
  if (r.jobs < 1) throw std::invalid_argument("jobs: " + std::to_string(r.jobs) + "; expected 1 or more");
  if (!r.only.empty() && r.name != "planar")
    throw std::invalid_argument("only: a planar campaign's option; campaign '" + r.name + "' runs every set");
  if (r.name == "planar") {
    PlanarCampaign campaign = loadPlanarCampaign(r.file, r.overrides);
    chooseSets(campaign, r.only);
    requireGnuplot(r.report);
    const std::array<int, 2> keep{campaign.figure_low, campaign.figure_high};
    writePlanarReport(campaign, runPlanarCampaign(campaign, r.jobs, keep), r.out, r.report);
  } else if (r.name == "spatial") {
    const SpatialCampaign campaign = loadSpatialCampaign(r.file, r.overrides);
    requireGnuplot(r.report);
    writeSpatialReport(campaign, runSpatialCampaign(campaign, r.jobs), r.out, r.report);
  } else if (r.name == "planar-lab") {
    const PlanarLab lab = loadPlanarLab(r.file, r.overrides);
    requireGnuplot(r.report);
    writePlanarLabReport(lab, runPlanarLab(lab, r.jobs), r.out, r.report);
  } else {
    throw std::invalid_argument("campaign '" + r.name + "'; expected planar, planar-lab or spatial");
  }
}

}  // namespace

void bindCampaigns(py::module_& m) {
  m.def(
      "_run_campaign",
      [](const std::string& name, const std::filesystem::path& file,
         const std::vector<std::string>& overrides, const std::vector<int>& only, int jobs,
         const std::filesystem::path& out, bool figures, const std::string& figure_format) {
        CampaignRequest r{
            .name = name, .file = file, .out = out, .overrides = overrides, .only = only, .jobs = jobs};
        r.report.figures = figures;
        r.report.format = parseFigureFormat(figure_format);
        const py::gil_scoped_release release;
        runCampaign(r);
      },
      py::arg("name"), py::arg("file"), py::arg("overrides"), py::arg("only"), py::arg("jobs"),
      py::arg("out"), py::arg("figures"), py::arg("figure_format"));
}

}  // namespace freefloat::python
