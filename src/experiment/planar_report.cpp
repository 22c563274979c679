#include "freefloat/experiment/planar_report.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "limit_warnings.hpp"
#include "text_file.hpp"

extern char** environ;

namespace freefloat {

const std::array<double, 6> kThesisHilMtMean{1.68e-2, 1.10e-2, 9.16e-3, 4.92e-3, 6.60e-2, 1.05e+0};
const std::array<double, 6> kThesisFfMean{7.97e-4, 2.44e-3, 2.28e-3, 4.53e-4, 2.43e-3, 2.40e-3};

namespace {

// A set by its own number: a campaign run with --only keeps the numbers of the sets file.
std::size_t setIndex(const PlanarCampaign& c, int number) {
  for (std::size_t i = 0; i < c.sets.size(); ++i)
    if (c.sets[i].number == number) return i;
  throw std::runtime_error("report: the campaign has no set " + std::to_string(number));
}

namespace fs = std::filesystem;
using experiment_detail::replaceDirectory;
using experiment_detail::SetWarnings;
using experiment_detail::TextFile;

constexpr auto kCompared = kComparedRuns;
constexpr std::array<const char*, 6> kMetricTitles{"Δp_x (kg m/s)", "Δp_y (kg m/s)", "Δh_z (kg m²/s)",
                                                   "Δr (m)",        "Δψ (rad)",      "Δθ (rad)"};

struct Stats {
  std::array<double, 6> mean{}, stddev{};
};

Stats stats(const CampaignOutcome& o, std::size_t scenario) {
  Stats s;
  const auto n = static_cast<double>(o.sets.size());
  for (const SetOutcome& set : o.sets) {
    const auto v = values(set.metrics[scenario]);
    for (std::size_t k = 0; k < 6; ++k) s.mean[k] += v[k] / n;
  }
  for (const SetOutcome& set : o.sets) {
    const auto v = values(set.metrics[scenario]);
    for (std::size_t k = 0; k < 6; ++k) s.stddev[k] += (v[k] - s.mean[k]) * (v[k] - s.mean[k]);
  }
  // The sample standard deviation over the sets, as the thesis's table gives it.
  for (double& x : s.stddev) x = o.sets.size() > 1 ? std::sqrt(x / (n - 1.0)) : 0.0;
  return s;
}

std::string sci(double x) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << x + 0.0;  // + 0.0: no "-0"
  return out.str();
}

std::string num(double x) {
  std::ostringstream out;
  out << std::setprecision(9) << x + 0.0;
  return out.str();
}

double reduction(double against, double value) {
  return against > 0.0 ? 100.0 * (1.0 - value / against) : 0.0;
}

void writeTables(const PlanarCampaign& c, const CampaignOutcome& o, const fs::path& dir) {
  {
    TextFile csv(dir / "sets.csv");
    csv << "set,name,group,scenario" << experiment_detail::unitColumns(kMetricKeys, kMetricUnits) << "\n";
    for (std::size_t i = 0; i < o.sets.size(); ++i)
      for (std::size_t s = 0; s < kCompared.size(); ++s) {
        const ExcitationSet& set = c.sets[i];
        csv << set.number << "," << set.name << "," << set.group << "," << runKey(kCompared[s]);
        for (double v : values(o.sets[i].metrics[s])) csv << "," << num(v);
        csv << "\n";
      }
    csv.close();
  }
  // Table 4.1 (HIL) and Table 4.2 (FF): one row per set, each scenario's six errors.
  const auto table = [&](const std::string& name, const std::string& title, std::size_t a, std::size_t b) {
    TextFile md(dir / (name + ".md"));
    md << "# " << title << "\n\nRMS errors against AT, " << c.duration << " s per run.\n\n| set | name |";
    for (std::size_t s : {a, b})
      for (const char* t : kMetricTitles) md << " " << runKey(kCompared[s]) << " " << t << " |";
    md << "\n|---|---|";
    for (int k = 0; k < 12; ++k) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < o.sets.size(); ++i) {
      md << "| " << c.sets[i].number << " | " << c.sets[i].name << " |";
      for (std::size_t s : {a, b})
        for (double v : values(o.sets[i].metrics[s])) md << " " << sci(v) << " |";
      md << "\n";
    }
    md.close();
  };
  table("table_hil", "HIL simulated-trajectory tracking (Table 4.1)", 0, 1);
  table("table_ff", "Force feedback (Table 4.2)", 2, 3);
  table("table_ff2", "Force feedback, III.35 against type 2 (ours)", 2, 4);
}

std::vector<SetWarnings> setWarnings(const PlanarCampaign& c, const CampaignOutcome& o) {
  std::vector<SetWarnings> out;
  for (std::size_t i = 0; i < o.sets.size(); ++i)
    out.push_back({c.sets[i].number, c.sets[i].name, &o.sets[i].warnings});
  return out;
}

void writeSummary(const PlanarCampaign& c, const CampaignOutcome& o, const fs::path& dir) {
  std::array<Stats, kCompared.size()> s;
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = stats(o, k);
  nlohmann::ordered_json j;
  j["campaign"] = c.file.string();
  j["sets"] = o.sets.size();
  j["duration_per_run"] = c.duration;
  j["simulated_seconds"] = o.simulated;  // the JSON keys: docs/campaign.md
  j["wall_seconds"] = o.wall;
  for (std::size_t k = 0; k < s.size(); ++k) {
    nlohmann::ordered_json m;
    for (std::size_t q = 0; q < 6; ++q) m[kMetricKeys[q]] = {{"mean", s[k].mean[q]}, {"std", s[k].stddev[q]}};
    j[runKey(kCompared[k])] = m;
  }
  nlohmann::ordered_json red, red_at, red_ff2, red_thesis;
  for (std::size_t q = 0; q < 6; ++q) {
    red[kMetricKeys[q]] = reduction(s[1].mean[q], s[2].mean[q]);
    red_at[kMetricKeys[q]] = reduction(s[1].mean[q], s[0].mean[q]);
    red_ff2[kMetricKeys[q]] = reduction(s[1].mean[q], s[4].mean[q]);
    red_thesis[kMetricKeys[q]] = reduction(kThesisHilMtMean[q], kThesisFfMean[q]);
  }
  j["reduction_pct"] = red;
  j["hil_at_reduction_pct"] = red_at;
  j["ff2_reduction_pct"] = red_ff2;
  j["thesis_reduction_pct"] = red_thesis;
  j["warnings"] = experiment_detail::warningsJson(setWarnings(c, o));
  TextFile json(dir / "summary.json");
  json << j.dump(2) << "\n";
  json.close();

  TextFile md(dir / "summary.md");
  md << "# Planar campaign: summary\n\n"
     << o.sets.size() << " sets, " << c.duration << " s per run, " << num(o.simulated) << " simulated s in "
     << std::setprecision(3) << o.wall << " s wall.\n\n";
  md << "Averages and sample standard deviations over the sets of the RMS errors against AT.\n\n| scenario |";
  for (const char* t : kMetricTitles) md << " " << t << " |";
  md << "\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < s.size(); ++k) {
    for (const auto& [label, v] : {std::pair{"average", s[k].mean}, std::pair{"std", s[k].stddev}}) {
      md << "| " << runKey(kCompared[k]) << ", " << label << " |";
      for (double x : v) md << " " << sci(x) << " |";
      md << "\n";
    }
  }
  md << "| thesis HIL-ASR-MT, average |";
  for (double x : kThesisHilMtMean) md << " " << sci(x) << " |";
  md << "\n| thesis FF-ASR, average |";
  for (double x : kThesisFfMean) md << " " << sci(x) << " |";
  md << "\n\nReduction of the average against HIL-ASR-MT (%; negative: larger).\n\n| |";
  for (const char* t : kMetricTitles) md << " " << t << " |";
  md << "\n|---|---|---|---|---|---|---|\n";
  const auto row = [&](const char* label, const std::array<double, 6>& base, const std::array<double, 6>& v) {
    md << "| " << label << " |";
    for (std::size_t q = 0; q < 6; ++q)
      md << " " << std::fixed << std::setprecision(2) << reduction(base[q], v[q]) << " |";
    md << "\n";
  };
  row("HIL-ASR-AT", s[1].mean, s[0].mean);
  row("FF-ASR", s[1].mean, s[2].mean);
  row("FF-COM-ASR", s[1].mean, s[3].mean);
  row("FF2-ASR", s[1].mean, s[4].mean);
  row("thesis FF-ASR", kThesisHilMtMean, kThesisFfMean);
  experiment_detail::writeWarnings(md, setWarnings(c, o));
  md.close();
}

// Time series of one set every 10 ms: errors against AT (Figures 4.1-4.3), momenta (4.4).
void writeSeries(const CampaignOutcome& o, const PlanarCampaign& c, int number, const fs::path& dir) {
  const SetOutcome& set = o.sets[setIndex(c, number)];
  const SrTrajectory& at = set.runs[0];
  const auto stride = static_cast<Eigen::Index>(std::max(1L, std::lround(0.01 / c.control_period)));
  TextFile f(dir / ("set" + std::to_string(number) + "_series.csv"));
  f << "time[s]";
  constexpr std::array<std::pair<const char*, const char*>, 7> kColumns{{{"dx", "m"},
                                                                         {"dy", "m"},
                                                                         {"dpsi", "rad"},
                                                                         {"dtheta", "rad"},
                                                                         {"px", "kg.m/s"},
                                                                         {"py", "kg.m/s"},
                                                                         {"hz", "kg.m^2/s"}}};
  for (std::size_t r = 0; r < kPlanarRuns.size(); ++r)
    for (const auto& [col, unit] : kColumns)
      f << ",/" << runKey(kPlanarRuns[r]) << "/" << col << "[" << unit << "]";
  f << "\n";
  const Eigen::Index n = at.pose.rows();
  for (Eigen::Index k = 0; k < n; k += stride) {
    f << num(at.t[static_cast<std::size_t>(k)]);
    for (const SrTrajectory& run : set.runs) {
      const Eigen::Index i = std::min(k, run.pose.rows() - 1);
      f << "," << num(run.pose(i, 0) - at.pose(k, 0)) << "," << num(run.pose(i, 1) - at.pose(k, 1)) << ","
        << num(run.pose(i, 2) - at.pose(k, 2)) << "," << num((run.joints.row(i) - at.joints.row(k)).norm())
        << "," << num(run.momentum(i, 0)) << "," << num(run.momentum(i, 1)) << "," << num(run.momentum(i, 2));
    }
    f << "\n";
  }
  f.close();
}

std::string seriesColumn(PlanarRun run, const char* col) {
  std::size_t r = 0;
  while (kPlanarRuns[r] != run) ++r;
  static constexpr std::array<const char*, 7> cols{"dx", "dy", "dpsi", "dtheta", "px", "py", "hz"};
  std::size_t c = 0;
  while (std::string_view(cols[c]) != col) ++c;
  return std::to_string(2 + r * cols.size() + c);
}

// Relative frequencies over the sets of log10 of each metric, in bins of a quarter decade,
// one file per metric: the bin's centre, then one column per compared scenario.
void writeHistograms(const CampaignOutcome& o, const fs::path& dir) {
  constexpr double kBin = 0.25;
  const auto n = static_cast<double>(o.sets.size());
  for (std::size_t q = 0; q < 6; ++q) {
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    const auto bin = [&](double v) { return static_cast<int>(std::floor(std::log10(v) / kBin)); };
    for (const SetOutcome& set : o.sets)
      for (const PlanarMetrics& m : set.metrics)
        if (const double v = values(m)[q]; v > 0.0) lo = std::min(lo, bin(v)), hi = std::max(hi, bin(v));
    TextFile f(dir / ("hist_" + std::string(kMetricKeys[q]) + ".csv"));
    // Dimensionless columns ([1]): the bin's centre in decades of the metric's SI unit, and
    // the fraction of the sets in it.
    f << "log10_" << kMetricKeys[q] << "_center[1]";
    for (PlanarRun r : kCompared) f << "," << runKey(r) << "[1]";
    f << "\n";
    for (int b = lo; b <= hi; ++b) {
      f << num((b + 0.5) * kBin);
      for (std::size_t s = 0; s < kCompared.size(); ++s) {
        int count = 0;
        for (const SetOutcome& set : o.sets)
          if (const double v = values(set.metrics[s])[q]; v > 0.0 && bin(v) == b) ++count;
        f << "," << num(count / n);
      }
      f << "\n";
    }
    f.close();
  }
}

void writeGnuplot(const PlanarCampaign& c, const fs::path& dir) {
  const std::string head =
      "set terminal svg size 900,800 dynamic enhanced font 'Sans,11' background rgb 'white'\n"
      "set datafile separator ','\nset key outside top center horizontal\nset grid\n";
  const auto errors = [&](const std::string& name, int set, PlanarRun a, PlanarRun b,
                          const std::string& title) {
    TextFile gp(dir / (name + ".gp"));
    const std::string data = "set" + std::to_string(set) + "_series.csv";
    gp << head << "set output '" << name << ".svg'\nset multiplot layout 4,1 title '" << title << " (set "
       << set << ": " << c.sets[setIndex(c, set)].name << ")'\n";
    const std::array<std::pair<const char*, const char*>, 4> panels{
        {{"dx", "Δx (m)"}, {"dy", "Δy (m)"}, {"dpsi", "Δψ (rad)"}, {"dtheta", "|Δθ| (rad)"}}};
    for (std::size_t p = 0; p < panels.size(); ++p) {
      gp << "set ylabel '" << panels[p].second << "'\n"
         << (p + 1 == panels.size() ? "set xlabel 't (s)'\n" : "unset xlabel\n")
         << (p == 0 ? "" : "unset key\n") << "plot '" << data
         << "' using 1:" << seriesColumn(a, panels[p].first) << " with lines lw 1.5 lc rgb '#D55E00' title '"
         << runKey(a) << "', '' using 1:" << seriesColumn(b, panels[p].first)
         << " with lines lw 1.5 lc rgb '#0072B2' title '" << runKey(b) << "'\n";
    }
    gp << "unset multiplot\n";
    gp.close();
  };
  errors("fig4_1_hil_errors_low", c.figure_low, PlanarRun::HilMt, PlanarRun::HilAt,
         "Errors against AT: HIL tracking MT and AT");
  errors("fig4_2_ff_errors_low", c.figure_low, PlanarRun::HilMt, PlanarRun::Ff,
         "Errors against AT: HIL-ASR-MT and FF-ASR");
  errors("fig4_3_ff_errors_high", c.figure_high, PlanarRun::HilMt, PlanarRun::Ff,
         "Errors against AT: HIL-ASR-MT and FF-ASR");
  {
    TextFile gp(dir / "fig4_4_momentum_low.gp");
    const std::string data = "set" + std::to_string(c.figure_low) + "_series.csv";
    gp << head << "set output 'fig4_4_momentum_low.svg'\nset multiplot layout 3,1 title 'SR momentum (set "
       << c.figure_low << ")'\n";
    const std::array<std::pair<const char*, const char*>, 3> panels{
        {{"px", "p_x (kg m/s)"}, {"py", "p_y (kg m/s)"}, {"hz", "h_z (kg m^2/s)"}}};
    for (std::size_t p = 0; p < panels.size(); ++p) {
      gp << "set ylabel '" << panels[p].second << "'\n"
         << (p + 1 == panels.size() ? "set xlabel 't (s)'\n" : "unset xlabel\n")
         << (p == 0 ? "" : "unset key\n") << "plot '" << data
         << "' using 1:" << seriesColumn(PlanarRun::AT, panels[p].first)
         << " with lines lw 2 lc rgb '#000000' title 'AT', '' using 1:"
         << seriesColumn(PlanarRun::HilMt, panels[p].first)
         << " with lines lw 1.5 lc rgb '#D55E00' title 'HIL-ASR-MT', '' using 1:"
         << seriesColumn(PlanarRun::Ff, panels[p].first)
         << " with lines lw 1.5 lc rgb '#0072B2' title 'FF-ASR'\n";
    }
    gp << "unset multiplot\n";
    gp.close();
  }
  // Histograms over the sets of log10 of each RMS error (the errors span decades), from the
  // bin files writeHistograms() wrote.
  const auto histogram = [&](const std::string& name, const std::string& title, std::size_t first) {
    TextFile gp(dir / (name + ".gp"));
    gp << head << "set output '" << name << ".svg'\nset multiplot layout 3,1 title '" << title << "'\n"
       << "set style fill solid 0.7 border -1\nset boxwidth 0.1\nset ylabel 'relative frequency'\n";
    for (std::size_t q = first; q < first + 3; ++q) {
      gp << "set xlabel 'log10 " << kMetricTitles[q] << "'\n"
         << (q == first ? "" : "unset key\n") << "plot 'hist_" << kMetricKeys[q]
         << ".csv' using ($1 - 0.06):3 with boxes lc rgb '#D55E00' title 'HIL-ASR-MT', '' using ($1 + 0.06):4"
         << " with boxes lc rgb '#0072B2' title 'FF-ASR'\n";
    }
    gp << "unset multiplot\n";
    gp.close();
  };
  histogram("fig4_5_trajectory_histograms", "Trajectory and joint errors over the sets", 3);
  histogram("fig4_6_momentum_histograms", "Momentum errors over the sets", 0);
}

int spawn(const std::string& program, const std::vector<std::string>& args, const fs::path& cwd, bool quiet) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool programAvailable(const std::string& program) { return spawn(program, {"--version"}, {}, true) == 0; }

bool runGnuplot(const std::string& program, const std::string& script, const fs::path& dir) {
  return spawn(program, {script}, dir, false) == 0;
}

void runFigureScripts(const fs::path& dir, const ReportOptions& options) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".gp") continue;
    if (!runGnuplot(options.gnuplot, entry.path().filename().string(), dir))
      throw std::runtime_error("report: " + options.gnuplot + " failed on " + entry.path().string());
  }
}

void writePlanarReport(const PlanarCampaign& c, const CampaignOutcome& o, const fs::path& dir,
                       const ReportOptions& options) {
  if (o.sets.size() != c.sets.size())
    throw std::runtime_error("report: the outcome does not match the campaign");
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "figures");
  writeTables(c, o, partial);
  writeSummary(c, o, partial);
  for (int number : {c.figure_low, c.figure_high})
    if (!o.sets[setIndex(c, number)].runs.empty()) writeSeries(o, c, number, partial / "figures");
  writeHistograms(o, partial / "figures");
  writeGnuplot(c, partial / "figures");
  if (options.figures) runFigureScripts(partial / "figures", options);
  replaceDirectory(partial, dir);
}

}  // namespace freefloat
