#include "freefloat/experiment/spatial_report.hpp"

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "limit_warnings.hpp"
#include "text_file.hpp"

namespace freefloat {

namespace {

namespace fs = std::filesystem;
using experiment_detail::replaceDirectory;
using experiment_detail::TextFile;

constexpr std::array<SpatialRun, 2> kEmulations{SpatialRun::FfTj, SpatialRun::FfOs};
constexpr std::array<const char*, 5> kTitles{"position (m)", "Euler angles (rad)", "joint angles (rad)",
                                             "linear momentum (kg m/s)", "angular momentum (kg m²/s)"};

std::string scientific3(double x) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(3) << x + 0.0;  // + 0.0: no "-0"
  return out.str();
}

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
      for (double v : values(o.sets[s].metrics[r])) f << "," << scientific3(v);
      f << "," << scientific3(o.sets[s].peak_speed_ratio[r]) << ","
        << scientific3(o.sets[s].peak_torque_ratio[r]) << "," << scientific3(o.sets[s].peak_position_ratio[r])
        << "\n";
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
       << scientific3(values(fig.free_motion)[k]) << " | " << (k < 3 ? scientific3(kThesisSpatial[k]) : "–");
    for (std::size_t r = 0; r < kEmulations.size(); ++r)
      md << " | " << scientific3(values(fig.metrics[r])[k]);
    md << " |\n";
  }
  const std::array<std::pair<const char*, std::array<double, 2> SpatialSetOutcome::*>, 3> peaks{
      {{"speed", &SpatialSetOutcome::peak_speed_ratio},
       {"torque", &SpatialSetOutcome::peak_torque_ratio},
       {"position", &SpatialSetOutcome::peak_position_ratio}}};
  for (const auto& [name, peak] : peaks)
    md << "| peak RP " << name << " / limit | – | – | " << scientific3((fig.*peak)[0]) << " | "
       << scientific3((fig.*peak)[1]) << " |\n";
  // A platform at a limit no longer does what the law asks: say so, for every set. Its speed
  // and torque here; its position is an end stop, a limit event with its time (below).
  for (std::size_t s = 0; s < o.sets.size(); ++s)
    for (const auto& [name, peak] : peaks)
      for (std::size_t r = 0; r < kEmulations.size(); ++r)
        if (std::string_view(name) != "position" && (o.sets[s].*peak)[r] >= 1.0)
          md << "\nWARNING: set " << c.sets[s].number << " (" << c.sets[s].name << "), "
             << runKey(kEmulations[r]) << ": the platform reached its " << name << " limit ("
             << scientific3((o.sets[s].*peak)[r]) << " of it); the emulation is not valid there.\n";
  std::vector<experiment_detail::SetWarnings> warnings;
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
        md << " | " << scientific3(mean);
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

// Figure 4.11's data: t, then per run (FREE, FF-TJ, FF-OS) x y z, φ θ ψ, the joints.
void writeFigure(const SpatialCampaign& c, const SpatialOutcome& o, const fs::path& dir) {
  const SpatialSetOutcome& fig = figureSet(c, o);
  if (fig.runs.size() != kSpatialRuns.size()) return;
  const auto nj = fig.runs[0].joints.cols();
  const Eigen::Index per_run = 6 + nj;
  TextFile f(dir / "fig4_11_series.csv");
  f << "time[s]";
  for (SpatialRun r : kSpatialRuns) {
    for (const char* a : {"x", "y", "z"}) f << ",/" << runKey(r) << "/" << a << "[m]";
    for (const char* a : {"phi", "theta", "psi"}) f << ",/" << runKey(r) << "/" << a << "[rad]";
    for (Eigen::Index k = 0; k < nj; ++k) f << ",/" << runKey(r) << "/q" << k + 1 << "[rad]";
  }
  f << "\n";
  Eigen::Index n = fig.runs[0].position.rows();
  for (const SpatialTrajectory& t : fig.runs) n = std::min(n, t.position.rows());
  for (Eigen::Index i = 0; i < n; i += 10) {  // every 10th tick: 100 Hz is plenty for a figure
    f << fig.runs[0].t[static_cast<std::size_t>(i)];
    for (const SpatialTrajectory& t : fig.runs) {
      for (int a = 0; a < 3; ++a) f << "," << t.position(i, a);
      for (int a = 0; a < 3; ++a) f << "," << t.euler(i, a);
      for (Eigen::Index k = 0; k < nj; ++k) f << "," << t.joints(i, k);
    }
    f << "\n";
  }
  f.close();
  const std::string head =
      "set terminal svg size 1000,900 dynamic enhanced font 'Sans,11' background rgb 'white'\n"
      "set datafile separator ','\nset key outside top center horizontal\nset grid\nset xlabel 't (s)'\n";
  const auto column = [&](std::size_t run, Eigen::Index k) {
    return 2 + static_cast<Eigen::Index>(run) * per_run + k;
  };
  const auto panel = [&](const std::string& name, const std::string& title, Eigen::Index first,
                         Eigen::Index count, const std::vector<std::string>& labels) {
    TextFile gp(dir / (name + ".gp"));
    gp << head << "set output '" << name << ".svg'\nset multiplot layout " << count << ",1 title '" << title
       << " (set " << c.figure_set << "): FREE blue, FF-TJ orange, FF-OS green dashed'\n";
    for (Eigen::Index k = 0; k < count; ++k) {
      gp << "set ylabel '" << labels[static_cast<std::size_t>(k)] << "'\n"
         << (k == 0 ? "" : "unset key\n") << "plot 'fig4_11_series.csv' using 1:" << column(0, first + k)
         << " with lines lw 1.5 lc rgb '#0072B2' title 'FREE', '' using 1:" << column(1, first + k)
         << " with lines lw 1.5 lc rgb '#D55E00' title 'FF-TJ', '' using 1:" << column(2, first + k)
         << " with lines lw 1.2 dt 2 lc rgb '#009E73' title 'FF-OS'\n";
    }
    gp << "unset multiplot\n";
    gp.close();
  };
  panel("fig4_11_position", "SR base position less its start", 0, 3, {"x (m)", "y (m)", "z (m)"});
  panel("fig4_11_euler", "SR base XYZ Euler angles (III.64)", 3, 3, {"φ (rad)", "θ (rad)", "ψ (rad)"});
  std::vector<std::string> joints;
  joints.reserve(static_cast<std::size_t>(nj));
  for (Eigen::Index k = 0; k < nj; ++k) joints.push_back("q" + std::to_string(k + 1) + " (rad)");
  panel("fig4_11_joints", "SR joint angles", 6, nj, joints);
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
