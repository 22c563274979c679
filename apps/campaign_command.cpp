// `freefloat campaign planar`: the 55-set planar campaign (Chapter IV), in parallel over the
// cores, with its tables, summary and figures (docs/campaign.md).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>

#include "arguments.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "data_directory.hpp"
#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/experiment/planar_lab.hpp"
#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/experiment/spatial_report.hpp"
#include "montecarlo_commands.hpp"
#include "progress.hpp"

namespace freefloat::apps {

namespace {

constexpr const char* kCampaignHelp = R"(Usage: freefloat campaign planar [OPTIONS]
       freefloat campaign planar-lab [OPTIONS]
       freefloat campaign spatial [OPTIONS]
       freefloat campaign montecarlo [FILE] [OPTIONS]
       freefloat campaign merge DIR... [OPTIONS]

planar      the 55-set planar campaign: HIL and force-feedback emulations against the SR's
            free-floating motion, Tables 4.1-4.2, Figures 4.1-4.6
planar-lab  the thesis's hardware experiment in simulation, with the lab's imperfections
spatial     the 19-coordinate spatial testbed: FF-TJ and FF-OS against the free SR, Figure 4.11
montecarlo  N planar emulations under drawn model errors, sensor and lab imperfections, with
            statistics; in shards, or as Slurm job arrays (--slurm)
merge       joins a Monte Carlo campaign's shards into its whole report

`freefloat campaign NAME --help` lists NAME's options (docs/campaign.md). Each exits 0, 1 on
an error (a bad campaign or sets file is reported before anything runs), 2 on a bad command
line.
)";

constexpr const char* kDataHelp = R"(
The shipped files are PREFIX/share/freefloat/experiments/ of an installed freefloat, or the
experiments/ of the source tree the binary was built in; FREEFLOAT_DATA_DIR=DIR overrides
(DIR holds models/, scenarios/, experiments/). Paths given on the command line are relative
to the current directory.
)";

constexpr const char* kPlanarHelp = R"(Usage: freefloat campaign planar [OPTIONS]

Runs the planar campaign (docs/campaign.md): for each excitation set, the ASR and the MSR
free-floating (AT, MT), HIL tracking of each on the testbed carrying the ASR (HIL-ASR-AT,
HIL-ASR-MT), force feedback (FF-ASR), force feedback with the centre-of-mass regulator
(FF-COM-ASR) and type-2 force feedback (FF2-ASR, ours), each compared with AT. Writes to DIR:
sets.csv, table_hil.md, table_ff.md, table_ff2.md (Tables 4.1-4.2), summary.md and
summary.json (averages, standard deviations, reductions beside the thesis's), figures/
(Figures 4.1-4.6 as SVG or PDF, with their data and gnuplot scripts).
The numbers do not depend on --jobs. Prints the summary; exit 0, 1 on an error (a bad
campaign or sets file is reported before anything runs), 2 on a bad command line.

Options:
  --campaign FILE        The campaign file (default: the shipped experiments/planar_campaign.yaml)
  --sets FILE            An excitation-sets file instead of the campaign's (docs/campaign.md)
  --set KEY.PATH=VALUE   Override a value of the campaign file (repeatable), e.g. --set duration=5
  --only LIST            Run only these set numbers, each once (e.g. 1,8,40); they keep their
                         numbers and names; figures from the first and last
  --jobs N               Threads (default: the number of cores)
  --out DIR              Where to write (default: campaign-planar)
  --figures FORMAT       svg (default), pdf or both: what gnuplot draws each figure as
  --no-figures           Write the figures' data and scripts but do not run gnuplot
  --quiet                No progress (on a terminal, a line rewritten in place; otherwise
                         a line to stderr every 10 s)
  -h, --help             Show this help
)";

constexpr const char* kLabHelp = R"(Usage: freefloat campaign planar-lab [OPTIONS]

Runs the thesis's hardware experiment in simulation (experiments/planar_lab.yaml:
scenarios/planar_lab.yaml with sensor noise, bias, quantisation, latency, encoder resolution
and a misaligned platform) once per controller variant, and writes lab.md, lab.json, the
series and lab_figure.svg (or .pdf) to DIR: RMS forces and torque as read (tared as the force
controller tares), RMS CoM speed, CoM drift, beside the thesis's hardware table. --set duration=600 is the long-run drift study. Exit 0,
1 on an error, 2 on a bad command line.

Options:
  --lab FILE             The lab file (default: the shipped experiments/planar_lab.yaml)
  --set KEY.PATH=VALUE   Override a value of the lab file (repeatable), e.g. --set duration=600
  --jobs N               Threads (default: the number of cores)
  --out DIR              Where to write (default: campaign-planar-lab)
  --figures FORMAT       svg (default), pdf or both: what gnuplot draws the figure as
  --no-figures           Write the figure's data and script but do not run gnuplot
  --quiet                No progress (on a terminal, a line rewritten in place; otherwise
                         a line to stderr every 10 s)
  -h, --help             Show this help
)";

constexpr const char* kSpatialHelp = R"(Usage: freefloat campaign spatial [OPTIONS]

Runs the 19-coordinate spatial testbed (experiments/spatial_campaign.yaml: the iiwa platform,
the 6-axis Mini40, the 6-DOF-arm SR; III.62-87): for each set of experiments/spatial_sets.yaml
the SR free-floating (FREE), gravity-compensated force feedback by the transpose Jacobian
(FF-TJ, the thesis's) and in operational space (FF-OS, ours), and writes sets.csv,
summary.md, summary.json (pos_rms, euler_rms, joint_rms, dp_rms, dh_rms per emulation) and
figures/ (Figure 4.11) to DIR. Exit 0, 1 on an error, 2 on a bad command line.

Options:
  --campaign FILE        The campaign file (default: the shipped experiments/spatial_campaign.yaml)
  --set KEY.PATH=VALUE   Override a value of the campaign file (repeatable), e.g. --set duration=60
  --jobs N               Threads (default: the number of cores)
  --out DIR              Where to write (default: campaign-spatial)
  --figures FORMAT       svg (default), pdf or both: what gnuplot draws each figure as
  --no-figures           Write the figures' data and scripts but do not run gnuplot
  --quiet                No progress (on a terminal, a line rewritten in place; otherwise
                         a line to stderr every 10 s)
  -h, --help             Show this help
)";

}  // namespace

CampaignOptions parseCampaignArguments(ArgumentCursor& cursor, const std::string& campaign) {
  const bool planar = campaign == "planar", lab = campaign == "planar-lab";
  if (!planar && !lab && campaign != "spatial")
    throw UsageError("unknown campaign '" + campaign +
                     "'; expected planar, planar-lab, spatial, montecarlo or merge (see --help)");
  const std::string file_flag = lab ? "--lab" : "--campaign";
  const char* shipped = planar ? "planar_campaign.yaml" : lab ? "planar_lab.yaml" : "spatial_campaign.yaml";
  CampaignOptions o{.out = "campaign-" + campaign};
  while (cursor.next()) {
    const std::string& n = cursor.name();
    if (n == "-h" || n == "--help") {
      o.help = true;
      return o;
    }
    if (n == file_flag)
      o.file = cursor.value();
    else if (n == "--set")
      o.overrides.push_back(overrideValue(cursor));
    else if (planar && n == "--sets")
      o.overrides.push_back("sets=" + std::filesystem::absolute(cursor.value()).string());
    else if (planar && n == "--only")
      o.only = parseNumberList("--only", "set", cursor.value());
    else if (n == "--jobs")
      o.jobs = parseWholeNumber("--jobs", cursor.value(), 1, kMaxJobs);
    else if (n == "--out")
      o.out = cursor.value();
    else if (parseReportOption(cursor, o.report))
      continue;
    else if (n == "--quiet")
      o.quiet = true;
    else
      throw UsageError("unknown option '" + n + "' (see freefloat campaign " + campaign + " --help)");
  }
  if (o.file.empty()) o.file = (dataDirectory() / "experiments" / shipped).string();
  return o;
}

bool parseReportOption(ArgumentCursor& cursor, ReportOptions& report) {
  if (cursor.name() == "--no-figures") {
    report.figures = false;
    return true;
  }
  if (cursor.name() != "--figures") return false;
  try {
    report.format = parseFigureFormat(cursor.value());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--figures: ") + e.what());
  }
  return true;
}

void requireGnuplot(const ReportOptions& report) {
  if (report.figures && !programAvailable(report.gnuplot))
    throw std::runtime_error("gnuplot not found (scripts/setup.sh installs it); or use --no-figures");
}

namespace {

int labCommand(ArgumentCursor& cursor) {
  const CampaignOptions o = parseCampaignArguments(cursor, "planar-lab");
  if (o.help) {
    std::cout << kLabHelp << kDataHelp;
    return static_cast<int>(kOk);
  }
  const PlanarLab lab = loadPlanarLab(o.file, o.overrides);
  requireGnuplot(o.report);
  const auto start = std::chrono::steady_clock::now();
  std::vector<LabRun> runs;
  {
    ProgressLine progress("campaign planar-lab", "simulated s", o.quiet);
    runs = runPlanarLab(lab, o.jobs, [&progress](double done, double total) { progress(done, total); });
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  writePlanarLabReport(lab, runs, o.out, o.report);
  std::ifstream table(std::filesystem::path(o.out) / "lab.md");
  std::cout << table.rdbuf() << "\nwritten to " << o.out << "/ (" << runs.size() << " runs of "
            << lab.duration << " s in " << std::setprecision(3) << wall << " s wall)\n";
  return static_cast<int>(kOk);
}

int spatialCommand(ArgumentCursor& cursor) {
  const CampaignOptions o = parseCampaignArguments(cursor, "spatial");
  if (o.help) {
    std::cout << kSpatialHelp << kDataHelp;
    return static_cast<int>(kOk);
  }
  const SpatialCampaign campaign = loadSpatialCampaign(o.file, o.overrides);
  requireGnuplot(o.report);
  SpatialOutcome outcome;
  {
    ProgressLine progress("campaign spatial", "sets", o.quiet);
    outcome =
        runSpatialCampaign(campaign, o.jobs, [&progress](int done, int total) { progress(done, total); });
  }
  writeSpatialReport(campaign, outcome, o.out, o.report);
  std::ifstream summary(std::filesystem::path(o.out) / "summary.md");
  std::cout << summary.rdbuf() << "\nwritten to " << o.out << "/ (" << std::setprecision(4)
            << outcome.simulated << " simulated s in " << outcome.wall << " s wall, "
            << outcome.simulated / outcome.wall << " simulated s per wall s, " << o.jobs << " jobs)\n";
  return static_cast<int>(kOk);
}

}  // namespace

int campaignCommand(std::span<const std::string> args) {
  return runCommand("campaign", [&] {
    ArgumentCursor cursor(args);
    if (!cursor.next() || cursor.name() == "-h" || cursor.name() == "--help") {
      std::cout << kCampaignHelp;
      return args.empty() ? static_cast<int>(kUsage) : static_cast<int>(kOk);
    }
    if (cursor.name() == "planar-lab") return labCommand(cursor);
    if (cursor.name() == "spatial") return spatialCommand(cursor);
    if (cursor.name() == "montecarlo") return monteCarloCommand(cursor);
    if (cursor.name() == "merge") return mergeCommand(cursor);
    const std::string name = cursor.name();  // a copy: the cursor moves on
    const CampaignOptions o = parseCampaignArguments(cursor, name);
    if (o.help) {
      std::cout << kPlanarHelp << kDataHelp;
      return static_cast<int>(kOk);
    }
    PlanarCampaign campaign = loadPlanarCampaign(o.file, o.overrides);
    const std::vector<int>& only = o.only;
    if (!only.empty()) {
      std::vector<ExcitationSet> chosen;
      for (int k : only) {
        if (k > static_cast<int>(campaign.sets.size()))
          throw UsageError("--only: set " + std::to_string(k) + " is past the last (" +
                           std::to_string(campaign.sets.size()) + ")");
        chosen.push_back(campaign.sets[static_cast<std::size_t>(k - 1)]);  // keeps its number and name
      }
      campaign.sets = std::move(chosen);
      campaign.figure_low = campaign.sets.front().number;
      campaign.figure_high = campaign.sets.back().number;
    }
    requireGnuplot(o.report);
    const std::array<int, 2> keep{campaign.figure_low, campaign.figure_high};
    CampaignOutcome outcome;
    {
      ProgressLine progress("campaign planar", "sets", o.quiet);
      outcome = runPlanarCampaign(campaign, o.jobs, keep,
                                  [&progress](int done, int total) { progress(done, total); });
    }
    writePlanarReport(campaign, outcome, o.out, o.report);
    std::ifstream summary(std::filesystem::path(o.out) / "summary.md");
    std::cout << summary.rdbuf() << "\nwritten to " << o.out << "/ (" << std::setprecision(4)
              << outcome.simulated << " simulated s in " << outcome.wall << " s wall, "
              << outcome.simulated / outcome.wall << " simulated s per wall s, " << o.jobs << " jobs)\n";
    return static_cast<int>(kOk);
  });
}

}  // namespace freefloat::apps
