#include "freefloat/experiment/planar_lab.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "figure_script.hpp"
#include "freefloat/control/force_feedback.hpp"
#include "freefloat/experiment/envelope.hpp"
#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/sim/simulation.hpp"
#include "text_file.hpp"

namespace freefloat {

namespace fs = std::filesystem;
using experiment_detail::replaceDirectory;
using experiment_detail::TextFile;

PlanarLab loadPlanarLab(const fs::path& file, std::span<const std::string> overrides) {
  ConfigNode root = loadConfigFile(file);
  for (const std::string& o : overrides) applyOverride(root, o);
  const ConfigReader r(root, "");
  r.expectKeys({"name", "scenario", "duration", "variants"});
  PlanarLab lab;
  lab.file = file;
  lab.scenario = r.at("scenario").filePath();
  lab.duration = r.at("duration").positive("s");
  for (const ConfigReader& v : r.at("variants").items()) {
    v.expectKeys({"name", "set"});
    LabVariant variant{v.at("name").string(), {}};
    if (auto s = v.optional("set"))
      for (const ConfigReader& o : s->items()) variant.overrides.push_back(o.string());
    lab.variants.push_back(std::move(variant));
  }
  if (lab.variants.empty()) throw r.at("variants").error("is empty", "at least one variant");
  // Every variant must make a valid scenario with a controller: checked before anything runs.
  for (const LabVariant& v : lab.variants) {
    std::vector<std::string> o = v.overrides;
    o.push_back("simulation.duration=" + std::to_string(lab.duration));
    const Scenario s = loadScenario(lab.scenario, o);
    if (s.controllers.empty())
      throw r.at("variants").error("variant '" + v.name + "' has no controller", "force feedback");
  }
  return lab;
}

namespace {

LabRun runVariant(const PlanarLab& lab, const LabVariant& variant,
                  const std::function<void(double)>& advanced) {
  std::vector<std::string> overrides = variant.overrides;
  overrides.push_back("simulation.duration=" + std::to_string(lab.duration));
  Scenario s = loadScenario(lab.scenario, overrides);
  s.run.log.file.clear();
  s.run.simulation.on_limit = SimulationSpec::OnLimit::Warn;  // every run completes; the report warns
  Simulation sim(s.plant, s.run, s.instruments);
  for (const ControllerSpec& spec : s.controllers)
    sim.addController(makeController(spec, sim.controlContext()));
  const PropertyTree& tree = sim.properties();
  const auto handle = [&](const char* path) {
    const auto p = tree.find(path);
    if (!p) throw std::runtime_error(std::string("lab: the run publishes no ") + path);
    return *p;
  };
  const Property fx = handle("/ft/measured/fx"), fy = handle("/ft/measured/fy"),
                 tz = handle("/ft/measured/tz"), cx = handle("/sr/com/position/x"),
                 cy = handle("/sr/com/position/y"), vx = handle("/sr/com/velocity/x"),
                 vy = handle("/sr/com/velocity/y"), px = handle("/q/rp_x"), py = handle("/q/rp_y");
  LabRun run;
  run.name = variant.name;
  // The lab's tare is the force controller's: the reading's mean over its first ticks at rest
  // (a Net F/T "bias"), subtracted from everything after. Without one, the reading as is.
  long tare_ticks = 0;
  for (const ControllerSpec& spec : s.controllers)
    if (const auto* ff = spec.configAs<ForceFeedbackConfig>())
      tare_ticks = std::max<long>(tare_ticks, ff->tare_samples);
  run.tare_seconds = static_cast<double>(tare_ticks) * s.run.simulation.control_period;
  Vector3 tare = Vector3::Zero();
  const double period = s.run.simulation.control_period;
  const long stride = std::max(1L, std::lround(0.01 / period));
  std::vector<double> rows;
  double sum_fx = 0, sum_fy = 0, sum_tz = 0, sum_v = 0;
  long n = 0, tick = 0;
  Vector2 start = Vector2::Zero();
  const RunSummary summary = sim.run([&](double t) {
    const Vector2 com(tree.value(cx), tree.value(cy));
    if (tick == 0) start = com;
    const double speed = std::hypot(tree.value(vx), tree.value(vy));
    const Vector3 reading(tree.value(fx), tree.value(fy), tree.value(tz));
    if (tick < tare_ticks) {
      tare += reading / static_cast<double>(tare_ticks);
    } else {
      const Vector3 tared = reading - tare;
      sum_fx += tared.x() * tared.x();
      sum_fy += tared.y() * tared.y();
      sum_tz += tared.z() * tared.z();
      sum_v += speed * speed;
      ++n;
    }
    const double drift = (com - start).norm();
    run.com_drift_max = std::max(run.com_drift_max, drift);
    run.com_drift_final = drift;
    run.platform_travel_max = std::max(run.platform_travel_max, std::hypot(tree.value(px), tree.value(py)));
    if (tick++ % stride == 0)
      rows.insert(rows.end(), {t, tree.value(fx), tree.value(fy), tree.value(tz), com.x(), com.y(), speed});
    // Reported every 100 ticks, not every tick: the workers share the report's lock.
    if (advanced && tick % 100 == 0) advanced(100.0 * period);
  });
  if (advanced) advanced(static_cast<double>(tick % 100) * period);
  if (n == 0) throw std::runtime_error("lab: the run is no longer than the force controller's tare");
  for (const LimitEvent& e : summary.limit_events) run.warnings.push_back(e.summary());
  // The series as the RMS values: tared (the tare window's rows against the final tare).
  for (std::size_t r = 0; r < rows.size(); r += 7)
    for (int c = 0; c < 3; ++c) rows[r + 1 + static_cast<std::size_t>(c)] -= tare[c];
  run.rms_fx = std::sqrt(sum_fx / static_cast<double>(n));
  run.rms_fy = std::sqrt(sum_fy / static_cast<double>(n));
  run.rms_tz = std::sqrt(sum_tz / static_cast<double>(n));
  run.rms_com_speed = std::sqrt(sum_v / static_cast<double>(n));
  run.series = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>>(
      rows.data(), static_cast<Eigen::Index>(rows.size() / 7), 7);
  return run;
}

}  // namespace

std::vector<LabRun> runPlanarLab(const PlanarLab& lab, int jobs,
                                 const std::function<void(double, double)>& progress) {
  std::vector<LabRun> runs(lab.variants.size());
  const double total = lab.duration * static_cast<double>(runs.size());
  double simulated = 0.0;
  std::mutex simulated_mutex;
  const std::function<void(double)> advanced = [&](double seconds) {
    if (!progress) return;
    const std::lock_guard lock(simulated_mutex);
    simulated += seconds;
    progress(std::min(simulated, total), total);
  };
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) try {
        runs[i] = runVariant(lab, lab.variants[i], advanced);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
      }
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < std::min<int>(jobs, static_cast<int>(runs.size())); ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return runs;
}

void writePlanarLabReport(const PlanarLab& lab, const std::vector<LabRun>& runs, const fs::path& dir,
                          const ReportOptions& options) {
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  {
    TextFile md(partial / "lab.md");
    md << "# Planar lab run\n\n"
       << lab.scenario.filename().string() << ", " << lab.duration
       << " s per run. Forces and torque as the sensor read them, through its imperfections, tared\n"
       << "as the force controller tares (the mean over its first " << runs.front().tare_seconds
       << " s at rest subtracted; RMS over the rest of the run);\n"
       << "the CoM speed and drift are the SR's true ones.\n\n"
       << "| controller | RMS F_x (N) | RMS F_y (N) | RMS τ_z (N m) | RMS CoM speed (m/s) | CoM drift, end "
          "(m) | CoM drift, max (m) | platform travel, max (m) |\n"
       << "|---|---|---|---|---|---|---|---|\n"
       << std::setprecision(3);
    for (const LabRun& r : runs)
      md << "| " << r.name << " | " << r.rms_fx << " | " << r.rms_fy << " | " << r.rms_tz << " | "
         << r.rms_com_speed << " | " << r.com_drift_final << " | " << r.com_drift_max << " | "
         << r.platform_travel_max << " |\n";
    md << "| thesis hardware, pure FF | 0.233 | 0.332 | 0.022 | 0.290 | | | |\n"
       << "| thesis hardware, FF + CoM regulator | 0.255 | 0.404 | 0.024 | 0.158 | | | |\n";
    for (const LabRun& r : runs)
      for (const std::string& w : r.warnings) md << "\nWARNING: " << r.name << ": " << w << "\n";
    md.close();
  }
  nlohmann::ordered_json j;
  j["scenario"] = lab.scenario.string();
  j["duration"] = lab.duration;
  for (const LabRun& r : runs)
    j["runs"].push_back({{"name", r.name},
                         {"tare_seconds", r.tare_seconds},
                         {"rms_fx", r.rms_fx},
                         {"rms_fy", r.rms_fy},
                         {"rms_tz", r.rms_tz},
                         {"rms_com_speed", r.rms_com_speed},
                         {"com_drift_final", r.com_drift_final},
                         {"com_drift_max", r.com_drift_max},
                         {"platform_travel_max", r.platform_travel_max},
                         {"warnings", r.warnings}});
  TextFile json(partial / "lab.json");
  json << j.dump(2) << "\n";
  json.close();
  // The series every 10 ms as logged; the figure from their min/max envelopes (600 s is 60 000
  // samples a run: a solid band of megabytes drawn whole), with the CoM's drift from its start.
  const auto writeTable = [](const fs::path& path, const MatrixX& data) {
    TextFile f(path);
    f << "time[s],fx[N],fy[N],tz[N.m],com_x[m],com_y[m],com_speed[m/s]"
      << (data.cols() > 7 ? ",com_drift[m]" : "") << "\n"
      << std::setprecision(9);
    for (Eigen::Index i = 0; i < data.rows(); ++i) {
      for (Eigen::Index c = 0; c < data.cols(); ++c) f << (c ? "," : "") << data(i, c);
      f << "\n";
    }
    f.close();
  };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const MatrixX& series = runs[k].series;
    writeTable(partial / ("lab_series_" + std::to_string(k + 1) + ".csv"), series);
    MatrixX figure(series.rows(), 8);
    figure.leftCols(7) = series;
    for (Eigen::Index i = 0; i < series.rows(); ++i)
      figure(i, 7) = std::hypot(series(i, 4) - series(0, 4), series(i, 5) - series(0, 5));
    writeTable(partial / ("lab_figure_" + std::to_string(k + 1) + ".csv"), minMaxEnvelope(figure));
  }
  TextFile gp(partial / "lab_figure.gp");
  // Three variants' names are long: their key in one column, the panels below it.
  const experiment_detail::PanelGrid grid{.rows = 3, .top = 0.83};
  gp << experiment_detail::figureHead("lab_figure", 900, 800) << "set multiplot title "
     << experiment_detail::quoted("Lab run: interface forces (tared) and the SR's centre of mass, " +
                                  experiment_detail::number(lab.duration) + " s")
     << "\n"
     << experiment_detail::keyAbove(0.895) << "set key vertical maxrows 3\nset format y '%g'\n";
  const std::array<experiment_detail::RunStyle, 3> styles{
      {{"#0072B2", 1.0, 1}, {"#D55E00", 1.0, 1}, {"#009E73", 1.0, 1}}};
  // The drift on a log scale: pure FF's tens of metres and the regulators' centimetres on one axis.
  struct Panel {
    int column;
    const char* label;
    double LabRun::*size;  // drawn largest first, so that the smaller traces stay on top
  };
  const std::array<Panel, 3> panels{{{2, "F_x (N)", &LabRun::rms_fx},
                                     {3, "F_y (N)", &LabRun::rms_fy},
                                     {8, "CoM drift |r − r_0| (m)", &LabRun::com_drift_max}}};
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const bool last = p + 1 == panels.size();
    double lo = 0.0, hi = 0.0;
    for (const LabRun& r : runs)
      if (r.series.rows() > 0 && !last) {
        lo = std::min(lo, r.series.col(panels[p].column - 1).minCoeff());
        hi = std::max(hi, r.series.col(panels[p].column - 1).maxCoeff());
      }
    gp << grid.margins(static_cast<int>(p), 0)
       << (last ? "set ytics autofreq\n" : experiment_detail::yTics(lo, hi)) << "set ylabel "
       << experiment_detail::quoted(panels[p].label) << "\n"
       << (last ? "set xlabel 't (s)'\nset format x '%g'\nset logscale y\nset format y '10^{%L}'\n"
                  "set yrange [1e-4:*]\n"
                : "unset xlabel\nset format x ''\n")
       << (p == 0 ? "" : "unset key\n") << "plot ";
    std::vector<std::size_t> order(runs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return runs[a].*panels[p].size > runs[b].*panels[p].size;
    });
    for (std::size_t i = 0; i < order.size(); ++i) {
      const std::size_t k = order[i];
      // On the log axis a drift below its 0.1 mm floor (a short run, the SR still at rest) is
      // drawn on the floor: gnuplot fails on a plot whose every point is outside its range.
      const std::string column = std::to_string(panels[p].column);
      gp << (i ? ", " : "") << "'lab_figure_" << k + 1
         << ".csv' using 1:" << (last ? "($" + column + " > 1e-4 ? $" + column + " : 1e-4)" : column) << " "
         << experiment_detail::lineStyle(styles[k % styles.size()]) << " title "
         << experiment_detail::quoted(runs[k].name);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  if (options.figures) runFigureScripts(partial, options);
  replaceDirectory(partial, dir);
}

}  // namespace freefloat
