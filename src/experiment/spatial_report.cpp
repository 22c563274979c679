#include "freefloat/experiment/spatial_report.hpp"

#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>

#include "figure_script.hpp"
#include "freefloat/experiment/envelope.hpp"
#include "limit_warnings.hpp"
#include "text_file.hpp"

namespace freefloat {

using experiment_detail::scientific;

namespace {

namespace fs = std::filesystem;
using experiment_detail::replaceDirectory;
using experiment_detail::TextFile;

constexpr std::array<SpatialRun, 2> kEmulations{SpatialRun::FfTj, SpatialRun::FfOs};
constexpr std::array<const char*, 5> kTitles{"position (m)", "Euler angles (rad)", "joint angles (rad)",
                                             "linear momentum (kg m/s)", "angular momentum (kg m²/s)"};

const SpatialSetOutcome& figureSet(const SpatialCampaign& c, const SpatialOutcome& o) {
  return o.sets[static_cast<std::size_t>(c.figure_set - 1)];
}

void writeSets(const SpatialCampaign& c, const SpatialOutcome& o, const fs::path& dir) {
  TextFile f(dir / "sets.csv");
  f << "set,name,run" << experiment_detail::unitColumns(kSpatialMetricKeys, kSpatialMetricUnits)
    << ",peak_speed_ratio,peak_torque_ratio,peak_position_ratio\n";
  for (std::size_t s = 0; s < o.sets.size(); ++s)
    for (std::size_t r = 0; r < kEmulations.size(); ++r) {
      f << c.sets[s].number << "," << c.sets[s].name << "," << runKey(kEmulations[r]);
      for (double v : values(o.sets[s].metrics[r])) f << "," << scientific(v, 3);
      f << "," << scientific(o.sets[s].peak_speed_ratio[r], 3) << ","
        << scientific(o.sets[s].peak_torque_ratio[r], 3) << ","
        << scientific(o.sets[s].peak_position_ratio[r], 3) << "\n";
    }
  f.close();
}

void writeSummary(const SpatialCampaign& c, const SpatialOutcome& o, const fs::path& dir) {
  const SpatialSetOutcome& fig = figureSet(c, o);
  const ExcitationSet& set = c.sets[static_cast<std::size_t>(c.figure_set - 1)];
  TextFile md(dir / "summary.md");
  md << "# Spatial emulation: " << c.duration << " s, set " << set.number << " (" << set.name << ")\n\n"
     << "RMS error norms against the SR free-floating (FREE).\n\n"
     << "| metric | FREE's own motion | thesis FF | FF-TJ | FF-OS |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < kSpatialMetricKeys.size(); ++k) {
    md << "| " << kSpatialMetricKeys[k] << " " << kTitles[k] << " | "
       << scientific(values(fig.free_motion)[k], 3) << " | "
       << (k < 3 ? scientific(kThesisSpatial[k], 3) : "–");
    for (std::size_t r = 0; r < kEmulations.size(); ++r)
      md << " | " << scientific(values(fig.metrics[r])[k], 3);
    md << " |\n";
  }
  const std::array<std::pair<const char*, std::array<double, 2> SpatialSetOutcome::*>, 3> peaks{
      {{"speed", &SpatialSetOutcome::peak_speed_ratio},
       {"torque", &SpatialSetOutcome::peak_torque_ratio},
       {"position", &SpatialSetOutcome::peak_position_ratio}}};
  for (const auto& [name, peak] : peaks)
    md << "| peak RP " << name << " / limit | – | – | " << scientific((fig.*peak)[0], 3) << " | "
       << scientific((fig.*peak)[1], 3) << " |\n";
  // A platform at a limit no longer does what the law asks: say so, for every set. Its speed
  // and torque (the first two peaks) here; its position is an end stop, a limit event with its
  // time (below).
  for (std::size_t s = 0; s < o.sets.size(); ++s)
    for (const auto& [name, peak] : std::span(peaks).first(2))
      for (std::size_t r = 0; r < kEmulations.size(); ++r)
        if ((o.sets[s].*peak)[r] >= 1.0)
          md << "\nWARNING: set " << c.sets[s].number << " (" << c.sets[s].name << "), "
             << runKey(kEmulations[r]) << ": the platform reached its " << name << " limit ("
             << scientific((o.sets[s].*peak)[r], 3) << " of it); the emulation is not valid there.\n";
  std::vector<experiment_detail::SetWarnings> warnings;
  warnings.reserve(o.sets.size());
  for (std::size_t s = 0; s < o.sets.size(); ++s)
    warnings.push_back({c.sets[s].number, c.sets[s].name, &o.sets[s].warnings});
  experiment_detail::writeWarnings(md, warnings);
  if (o.sets.size() > 1) {
    md << "\nMean over all " << o.sets.size() << " sets:\n\n| metric | FF-TJ | FF-OS |\n|---|---|---|\n";
    for (std::size_t k = 0; k < kSpatialMetricKeys.size(); ++k) {
      md << "| " << kSpatialMetricKeys[k];
      for (std::size_t r = 0; r < kEmulations.size(); ++r) {
        double mean = 0.0;
        for (const SpatialSetOutcome& s : o.sets)
          mean += values(s.metrics[r])[k] / static_cast<double>(o.sets.size());
        md << " | " << scientific(mean, 3);
      }
      md << " |\n";
    }
  }
  md.close();

  nlohmann::ordered_json j;
  j["set"] = set.name;
  j["duration_s"] = c.duration;
  nlohmann::ordered_json free;  // FREE's own motion from its start: the scale of the errors
  for (std::size_t k = 0; k < kSpatialMetricKeys.size(); ++k)
    free[kSpatialMetricKeys[k]] = values(fig.free_motion)[k];
  j["FREE"] = free;
  j["thesis"] = {
      {"pos_rms", kThesisSpatial[0]}, {"euler_rms", kThesisSpatial[1]}, {"joint_rms", kThesisSpatial[2]}};
  for (std::size_t r = 0; r < kEmulations.size(); ++r) {
    nlohmann::ordered_json e;
    const auto v = values(fig.metrics[r]);
    for (std::size_t k = 0; k < kSpatialMetricKeys.size(); ++k) e[kSpatialMetricKeys[k]] = v[k];
    e["duration_s"] = c.duration;
    e["peak_speed_ratio"] = fig.peak_speed_ratio[r];
    e["peak_torque_ratio"] = fig.peak_torque_ratio[r];
    e["peak_position_ratio"] = fig.peak_position_ratio[r];
    nlohmann::ordered_json per_set = nlohmann::ordered_json::array();
    for (std::size_t s = 0; s < o.sets.size(); ++s) {
      nlohmann::ordered_json row{{"set", c.sets[s].name}};
      const auto w = values(o.sets[s].metrics[r]);
      for (std::size_t k = 0; k < kSpatialMetricKeys.size(); ++k) row[kSpatialMetricKeys[k]] = w[k];
      per_set.push_back(row);
    }
    e["sets"] = per_set;
    j[runKey(kEmulations[r])] = e;
  }
  j["simulated_seconds"] = o.simulated;
  j["wall_seconds"] = o.wall;
  j["warnings"] = experiment_detail::warningsJson(warnings);
  TextFile js(dir / "summary.json");
  js << j.dump(2) << "\n";
  js.close();
}

// Figure 4.11's data: t, then per run (FREE, FF-TJ, FF-OS) x y z, φ θ ψ, the joints; every 10th
// tick (100 Hz is plenty for a figure), or its min/max envelope when a figure cannot show that many.
void writeFigure(const SpatialCampaign& c, const SpatialOutcome& o, const fs::path& dir) {
  const SpatialSetOutcome& fig = figureSet(c, o);
  if (fig.runs.size() != kSpatialRuns.size()) return;
  const auto nj = fig.runs[0].joints.cols();
  const Eigen::Index per_run = 6 + nj;
  Eigen::Index n = fig.runs[0].position.rows();
  for (const SpatialTrajectory& t : fig.runs) n = std::min(n, t.position.rows());
  MatrixX data((n + 9) / 10, 1 + per_run * static_cast<Eigen::Index>(fig.runs.size()));
  for (Eigen::Index i = 0, row = 0; i < n; i += 10, ++row) {
    data(row, 0) = fig.runs[0].t[static_cast<std::size_t>(i)];
    for (std::size_t r = 0; r < fig.runs.size(); ++r) {
      const SpatialTrajectory& t = fig.runs[r];
      const Eigen::Index at = 1 + static_cast<Eigen::Index>(r) * per_run;
      data.block(row, at, 1, 3) = t.position.row(i);
      data.block(row, at + 3, 1, 3) = t.euler.row(i);
      data.block(row, at + 6, 1, nj) = t.joints.row(i);
    }
  }
  // The laws' joint errors against FREE: milliradians on angles of half a radian, which the
  // angles' own panels cannot show apart. Taken before the envelope (the envelope of a
  // difference is not the difference of the envelopes).
  MatrixX errors(data.rows(), 1 + 2 * nj);
  errors.col(0) = data.col(0);
  for (Eigen::Index r = 1; r < 3; ++r)
    errors.middleCols(1 + (r - 1) * nj, nj) =
        data.middleCols(1 + r * per_run + 6, nj) - data.middleCols(7, nj);
  errors = minMaxEnvelope(errors);
  data = minMaxEnvelope(data);
  {
    TextFile e(dir / "fig4_11_joint_errors.csv");
    e << "time[s]";
    for (SpatialRun r : {SpatialRun::FfTj, SpatialRun::FfOs})
      for (Eigen::Index k = 0; k < nj; ++k) e << ",/" << runKey(r) << "/dq" << k + 1 << "[rad]";
    e << "\n";
    for (Eigen::Index i = 0; i < errors.rows(); ++i) {
      for (Eigen::Index j = 0; j < errors.cols(); ++j) e << (j ? "," : "") << errors(i, j);
      e << "\n";
    }
    e.close();
  }
  TextFile f(dir / "fig4_11_series.csv");
  f << "time[s]";
  for (SpatialRun r : kSpatialRuns) {
    for (const char* a : {"x", "y", "z"}) f << ",/" << runKey(r) << "/" << a << "[m]";
    for (const char* a : {"phi", "theta", "psi"}) f << ",/" << runKey(r) << "/" << a << "[rad]";
    for (Eigen::Index k = 0; k < nj; ++k) f << ",/" << runKey(r) << "/q" << k + 1 << "[rad]";
  }
  f << "\n";
  for (Eigen::Index i = 0; i < data.rows(); ++i) {
    for (Eigen::Index j = 0; j < data.cols(); ++j) f << (j ? "," : "") << data(i, j);
    f << "\n";
  }
  f.close();
  const auto column = [&](std::size_t run, Eigen::Index k) {
    return 2 + static_cast<Eigen::Index>(run) * per_run + k;
  };
  // FREE solid, FF-TJ and FF-OS dashed over it in other colours (Okabe-Ito): the laws' traces
  // lie close to FREE's and must stay apart from it.
  const std::array<experiment_detail::RunStyle, 3> styles{
      {{"#000000", 2.5, 1}, {"#D55E00", 1.5, 2}, {"#0072B2", 1.5, 4}}};
  // The traces of `runs` (indices into styles and kSpatialRuns) from `file` (`table` written),
  // whose gnuplot column of run r's k-th panel is column(r, first + k); labels: (name, SI unit).
  const auto figure = [&](const std::string& name, const std::string& title, Eigen::Index first,
                          const std::vector<std::pair<std::string, std::string>>& labels, int cols,
                          const std::string& file, const MatrixX& table, const std::vector<std::size_t>& runs,
                          const std::function<Eigen::Index(std::size_t, Eigen::Index)>& column) {
    const auto count = static_cast<int>(labels.size());
    const experiment_detail::PanelGrid grid{.rows = (count + cols - 1) / cols, .cols = cols};
    TextFile gp(dir / (name + ".gp"));
    gp << experiment_detail::figureHead(name, 1000, 900) << "set multiplot title "
       << experiment_detail::quoted(title + ", set " + std::to_string(c.figure_set) + " (" +
                                    c.sets[static_cast<std::size_t>(c.figure_set - 1)].name + ")")
       << "\n"
       << experiment_detail::keyAbove() << "set format y '%g'\n";
    for (int k = 0; k < count; ++k) {
      const int row = k / cols, col = k % cols;
      const bool bottom = row + 1 == grid.rows || k + cols >= count;
      double lo = 0.0, hi = 0.0;
      for (std::size_t run : runs) {
        lo = std::min(lo, table.col(column(run, first + k) - 1).minCoeff());
        hi = std::max(hi, table.col(column(run, first + k) - 1).maxCoeff());
      }
      const auto axis =
          experiment_detail::axisUnit(std::max(-lo, hi), labels[static_cast<std::size_t>(k)].second);
      gp << grid.margins(row, col) << experiment_detail::yTics(lo * axis.factor, hi * axis.factor)
         << "set ylabel "
         << experiment_detail::quoted(labels[static_cast<std::size_t>(k)].first + " (" + axis.unit + ")")
         << "\n"
         << (bottom ? "set xlabel 't (s)'\nset format x '%g'\n" : "unset xlabel\nset format x ''\n")
         << (k == 0 ? "" : "unset key\n") << "plot ";
      for (std::size_t i = 0; i < runs.size(); ++i)
        gp << (i ? ", ''" : "'" + file + "'") << " using 1:($" << column(runs[i], first + k) << "*"
           << axis.factor << ") " << experiment_detail::lineStyle(styles[runs[i]]) << " title '"
           << runKey(kSpatialRuns[runs[i]]) << "'";
      gp << "\n";
    }
    gp << "unset multiplot\n";
    gp.close();
  };
  const std::vector<std::size_t> all{0, 1, 2}, laws{1, 2};
  figure("fig4_11_position", "SR base position less its start", 0, {{"x", "m"}, {"y", "m"}, {"z", "m"}}, 1,
         "fig4_11_series.csv", data, all, column);
  figure("fig4_11_euler", "SR base XYZ Euler angles (III.64)", 3, {{"φ", "rad"}, {"θ", "rad"}, {"ψ", "rad"}},
         1, "fig4_11_series.csv", data, all, column);
  std::vector<std::pair<std::string, std::string>> joints, joint_errors;
  for (Eigen::Index k = 0; k < nj; ++k) {
    joints.emplace_back("q_{" + std::to_string(k + 1) + "}", "rad");
    joint_errors.emplace_back("Δq_{" + std::to_string(k + 1) + "}", "rad");
  }
  // A panel per joint in two columns: six stacked panels of three traces each were too flat to
  // read. The laws' errors beside them, where their traces part.
  const int cols = nj > 3 ? 2 : 1;
  figure("fig4_11_joints", "SR joint angles", 6, joints, cols, "fig4_11_series.csv", data, all, column);
  figure("fig4_11_joint_errors", "SR joint angles less FREE's", 0, joint_errors, cols,
         "fig4_11_joint_errors.csv", errors, laws,
         [nj](std::size_t run, Eigen::Index k) { return 2 + static_cast<Eigen::Index>(run - 1) * nj + k; });
}

}  // namespace

void writeSpatialReport(const SpatialCampaign& c, const SpatialOutcome& o, const fs::path& dir,
                        const ReportOptions& options) {
  if (o.sets.size() != c.sets.size())
    throw std::runtime_error("report: the outcome does not match the campaign");
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial / "figures");
  writeSets(c, o, partial);
  writeSummary(c, o, partial);
  writeFigure(c, o, partial / "figures");
  if (options.figures) runFigureScripts(partial / "figures", options);
  replaceDirectory(partial, dir);
}

}  // namespace freefloat
