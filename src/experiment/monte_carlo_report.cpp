#include "freefloat/experiment/monte_carlo_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "figure_script.hpp"
#include "freefloat/io/number_text.hpp"
#include "text_file.hpp"

namespace freefloat {

namespace fs = std::filesystem;
using experiment_detail::TextFile;

ValueStats valueStats(std::vector<double> x) {
  ValueStats s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  const auto n = static_cast<double>(x.size());
  for (double v : x) s.mean += v / n;
  for (double v : x) s.std += (v - s.mean) * (v - s.mean);
  s.std = x.size() > 1 ? std::sqrt(s.std / (n - 1.0)) : 0.0;
  s.ci95 = x.size() > 1 ? studentQuantile(0.975, n - 1.0) * s.std / std::sqrt(n) : 0.0;
  const auto percentile = [&](double p) {
    const double h = (n - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, x.size() - 1);
    return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
  };
  s.min = x.front();
  s.max = x.back();
  s.p05 = percentile(0.05);
  s.p50 = percentile(0.50);
  s.p95 = percentile(0.95);
  return s;
}

using experiment_detail::scientific;

namespace {

constexpr const char* kPartFile = "part.json";

std::string fixed(double x, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << x + 0.0;
  return out.str();
}

std::string column(const MonteCarlo& mc, std::size_t e, std::size_t q) {
  return mc.emulations[e] + "." + mc.value_keys[q] + "[" + mc.value_units[q] + "]";
}

std::string header(const MonteCarlo& mc) {
  std::string h = "run[1],set[1],sensor_seed[1]";
  for (const MonteCarloVariable& v : mc.variables)
    for (const DrawnKey& k : v.keys) h += "," + k.path + "[" + v.unit + "]";
  for (std::size_t e = 0; e < mc.emulations.size(); ++e)
    for (std::size_t q = 0; q < mc.value_keys.size(); ++q) h += "," + column(mc, e, q);
  return h + ",limits[1]";
}

void writeRuns(const MonteCarlo& mc, std::span<const MonteCarloRun> runs, const fs::path& file) {
  TextFile f(file);
  f << header(mc) << "\n";
  for (const MonteCarloRun& r : runs) {
    f << r.draw.run << "," << r.draw.set << "," << std::to_string(r.draw.sensor_seed);
    for (double v : r.draw.values) f << "," << shortestText(v);
    for (const EmulationResult& e : r.results)
      for (const std::optional<double>& v : e.values) f << "," << (v ? shortestText(*v) : std::string());
    f << "," << r.limits << "\n";
  }
  f.close();
}

// Per emulation and value, the runs' values that are defined.
std::vector<double> series(std::span<const MonteCarloRun> runs, std::size_t e, std::size_t q) {
  std::vector<double> out;
  for (const MonteCarloRun& r : runs)
    if (const std::optional<double>& v = r.results[e].values[q]) out.push_back(*v);
  return out;
}

// Per-run reduction of an error against the baseline's in the same run: 1 − e/b (runs where b > 0).
std::vector<double> pairedReductions(std::span<const MonteCarloRun> runs, std::size_t e, std::size_t q,
                                     int& wins) {
  std::vector<double> out;
  wins = 0;
  for (const MonteCarloRun& r : runs) {
    const double b = r.results[0].values[q].value(), x = r.results[e].values[q].value();
    if (x < b) ++wins;
    if (b > 0.0) out.push_back(100.0 * (1.0 - x / b));
  }
  return out;
}

nlohmann::ordered_json statsJson(const ValueStats& s) {
  return {{"n", s.n},     {"mean", s.mean}, {"std", s.std}, {"ci95", s.ci95}, {"min", s.min},
          {"p05", s.p05}, {"p50", s.p50},   {"p95", s.p95}, {"max", s.max}};
}

void writeStatistics(const MonteCarlo& mc, std::span<const MonteCarloRun> runs, const fs::path& dir) {
  TextFile csv(dir / "statistics.csv");
  csv << "emulation,value,unit,n[1],mean,std,ci95,min,p05,p50,p95,max\n";
  nlohmann::ordered_json j;
  // Whole paths: a merged report names the files as the one run from anywhere does.
  j["montecarlo"] = fs::weakly_canonical(fs::absolute(mc.file)).string();
  j["campaign"] = fs::weakly_canonical(fs::absolute(mc.campaign_file)).string();
  j["name"] = mc.name;
  j["runs"] = mc.runs;
  j["seed"] = mc.seed;
  j["sets"] = mc.sets;
  j["reference"] = mc.reference;
  j["duration_per_run"] = mc.duration;
  nlohmann::ordered_json variables = nlohmann::ordered_json::object();
  for (const MonteCarloVariable& v : mc.variables) {
    nlohmann::ordered_json keys = nlohmann::ordered_json::array();
    for (const DrawnKey& k : v.keys) keys.push_back(k.path);
    variables[v.name] = {{"keys", keys},
                         {"distribution", v.distribution.describe()},
                         {"unit", v.unit},
                         {"shared", v.shared},
                         {"whole", v.whole}};
  }
  j["variables"] = variables;

  const std::size_t nv = mc.value_keys.size();
  std::vector<std::vector<ValueStats>> stats(mc.emulations.size(), std::vector<ValueStats>(nv));
  for (std::size_t e = 0; e < mc.emulations.size(); ++e) {
    nlohmann::ordered_json m;
    for (std::size_t q = 0; q < nv; ++q) {
      stats[e][q] = valueStats(series(runs, e, q));
      const ValueStats& s = stats[e][q];
      csv << mc.emulations[e] << "," << mc.value_keys[q] << "," << mc.value_units[q] << "," << s.n;
      for (double x : {s.mean, s.std, s.ci95, s.min, s.p05, s.p50, s.p95, s.max})
        csv << "," << shortestText(x);
      csv << "\n";
      m[mc.value_keys[q]] = statsJson(s);
    }
    j["emulations"][mc.emulations[e]] = m;
  }
  csv.close();

  // Against the baseline: the reduction of the means (as the planar campaign reports), the
  // per-run reductions' statistics, and how often the emulation's error is the smaller.
  const std::string& baseline = mc.emulations[0];
  j["baseline"] = baseline;
  std::vector<std::vector<std::pair<ValueStats, int>>> paired(
      mc.emulations.size(), std::vector<std::pair<ValueStats, int>>(mc.errors));
  for (std::size_t e = 1; e < mc.emulations.size(); ++e) {
    nlohmann::ordered_json m;
    for (std::size_t q = 0; q < mc.errors; ++q) {
      int wins = 0;
      paired[e][q] = {valueStats(pairedReductions(runs, e, q, wins)), wins};
      const double b = stats[0][q].mean;
      m[mc.value_keys[q]] = {
          {"reduction_of_mean_pct", b > 0.0 ? 100.0 * (1.0 - stats[e][q].mean / b) : 0.0},
          {"paired_reduction_pct", statsJson(paired[e][q].first)},
          {"smaller_fraction", static_cast<double>(wins) / static_cast<double>(runs.size())}};
    }
    j["against_baseline"][mc.emulations[e]] = m;
  }
  std::vector<int> limited;
  for (const MonteCarloRun& r : runs)
    if (r.limits > 0) limited.push_back(r.draw.run);
  j["runs_with_limits"] = limited;
  TextFile json(dir / "summary.json");
  json << j.dump(2) << "\n";
  json.close();

  TextFile md(dir / "summary.md");
  md << "# Monte Carlo: " << mc.name << "\n\n"
     << mc.runs << " runs of " << mc.duration << " s (seed " << mc.seed << "), "
     << (mc.sets.size() == 1 ? "set " + std::to_string(mc.sets[0])
                             : "each on a set drawn from " + std::to_string(mc.sets.size()))
     << "; every emulation compared with the SR's free-floating motion (" << mc.reference << ").\n\n";
  if (!mc.variables.empty()) {
    md << "| variable | keys | distribution |\n|---|---|---|\n";
    for (const MonteCarloVariable& v : mc.variables) {
      md << "| " << v.name
         << (v.shared            ? " (one draw)"
             : v.keys.size() > 1 ? " (each key its own)"
                                 : "")
         << " | ";
      for (std::size_t k = 0; k < v.keys.size(); ++k) md << (k ? ", " : "") << "`" << v.keys[k].path << "`";
      md << " | " << v.distribution.describe() << (v.unit == "1" ? "" : " " + v.unit)
         << (v.whole ? ", rounded" : "") << " |\n";
    }
    md << "\n";
  }
  md << "Mean ± 95 % confidence interval of the mean, median and 95th percentile over the runs.\n\n"
     << "| emulation | value | mean ± ci95 | p50 | p95 |\n|---|---|---|---|---|\n";
  for (std::size_t e = 0; e < mc.emulations.size(); ++e)
    for (std::size_t q = 0; q < nv; ++q) {
      const ValueStats& s = stats[e][q];
      if (s.n == 0) continue;
      md << "| " << mc.emulations[e] << " | " << mc.value_keys[q] << " [" << mc.value_units[q] << "] | "
         << scientific(s.mean, 2) << " ± " << scientific(s.ci95, 2) << " | " << scientific(s.p50, 2) << " | "
         << scientific(s.p95, 2) << " |\n";
    }
  if (mc.emulations.size() > 1) {
    md << "\nAgainst " << baseline
       << ": reduction of the mean (%), the per-run reduction's mean ± ci95 (%), and the fraction of runs "
          "whose error is the smaller.\n\n| emulation | value | of the mean | per run | smaller |\n"
          "|---|---|---|---|---|\n";
    for (std::size_t e = 1; e < mc.emulations.size(); ++e)
      for (std::size_t q = 0; q < mc.errors; ++q) {
        const double b = stats[0][q].mean;
        const auto& [p, wins] = paired[e][q];
        md << "| " << mc.emulations[e] << " | " << mc.value_keys[q] << " | "
           << (b > 0.0 ? fixed(100.0 * (1.0 - stats[e][q].mean / b), 1) : std::string("–")) << " | "
           << fixed(p.mean, 1) << " ± " << fixed(p.ci95, 1) << " | "
           << fixed(static_cast<double>(wins) / static_cast<double>(runs.size()), 3) << " |\n";
      }
  }
  if (!limited.empty()) {
    md << "\nWARNING: " << limited.size() << " runs crossed a limit (runs.csv, column limits): ";
    for (std::size_t k = 0; k < limited.size() && k < 20; ++k) md << (k ? ", " : "") << limited[k];
    md << (limited.size() > 20 ? ", ..." : "") << "\n";
  }
  md.close();
}

using experiment_detail::figureHead;
using experiment_detail::keyAbove;
using experiment_detail::PanelGrid;
using experiment_detail::quoted;

constexpr std::array<const char*, 5> kColors{"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00"};
constexpr double kDecadesPerBin = 0.1;  // decades per histogram bin

// cdf.csv: per emulation and error, its values sorted, against the fraction of runs at or below;
// hist_KEY.csv: the fraction of runs per tenth of a decade of the error. gnuplot draws both.
void writeFigures(const MonteCarlo& mc, std::span<const MonteCarloRun> runs, const fs::path& dir) {
  const std::size_t ne = mc.emulations.size();
  const auto n = static_cast<double>(runs.size());
  TextFile cdf(dir / "cdf.csv");
  cdf << "fraction[1]";
  std::vector<std::vector<double>> sorted;
  for (std::size_t e = 0; e < ne; ++e)
    for (std::size_t q = 0; q < mc.errors; ++q) {
      cdf << "," << column(mc, e, q);
      sorted.push_back(series(runs, e, q));
      std::sort(sorted.back().begin(), sorted.back().end());
    }
  cdf << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    cdf << shortestText((static_cast<double>(i) + 1.0) / n);
    for (const std::vector<double>& s : sorted) cdf << "," << shortestText(s[i]);
    cdf << "\n";
  }
  cdf.close();

  TextFile gp(dir / "montecarlo_cdf.gp");
  const PanelGrid grid{
      .rows = 2, .cols = 3, .left = 0.07, .top = 0.86, .bottom = 0.09, .hgap = 0.06, .vgap = 0.12};
  gp << figureHead("montecarlo_cdf", 1100, 700) << "set multiplot title "
     << quoted("Monte Carlo: " + mc.name + ", CDF of each error over " + std::to_string(runs.size()) +
               " runs")
     << "\n"
     << keyAbove(0.93) << "set logscale x\nset format x '10^{%L}'\nset yrange [0:1]\n";
  std::ostringstream hist_gp;
  hist_gp << figureHead("montecarlo_histograms", 1100, 700) << "set multiplot title "
          << quoted("Monte Carlo: " + mc.name + ", runs per tenth of a decade") << "\n"
          << keyAbove(0.93) << "set style fill transparent solid 0.35 noborder\n";
  for (std::size_t q = 0; q < mc.errors; ++q) {
    const int row = static_cast<int>(q / 3), col = static_cast<int>(q % 3);
    const std::string title = mc.value_keys[q] + " (" + mc.value_units[q] + ")";
    gp << grid.margins(row, col) << "set xlabel " << quoted(title) << "\n"
       << "set ylabel " << (col == 0 ? "'fraction of runs'" : "''") << "\n"
       << (q == 0 ? "" : "unset key\n") << "plot ";
    for (std::size_t e = 0; e < ne; ++e)
      gp << (e ? ", " : "") << "'cdf.csv' skip 1 using " << 2 + e * mc.errors + q
         << ":1 with steps lw 1.5 lc rgb '" << kColors[e % kColors.size()] << "' title "
         << quoted(mc.emulations[e]);
    gp << "\n";

    // Bins shared by every emulation, over the decades the positive values span.
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t e = 0; e < ne; ++e)
      for (double v : sorted[e * mc.errors + q])
        if (v > 0.0) lo = std::min(lo, std::log10(v)), hi = std::max(hi, std::log10(v));
    const std::string file = "hist_" + mc.value_keys[q] + ".csv";
    TextFile h(dir / file);
    h << "log10_" << mc.value_keys[q] << "_center[1]";
    for (const std::string& e : mc.emulations) h << "," << e << "[1]";
    h << "\n";
    if (lo <= hi) {
      const auto first = static_cast<int>(std::floor(lo / kDecadesPerBin)),
                 last = static_cast<int>(std::floor(hi / kDecadesPerBin));
      for (int b = first; b <= last; ++b) {
        h << shortestText((b + 0.5) * kDecadesPerBin);
        for (std::size_t e = 0; e < ne; ++e) {
          int count = 0;
          for (double v : sorted[e * mc.errors + q])
            if (v > 0.0 && static_cast<int>(std::floor(std::log10(v) / kDecadesPerBin)) == b) ++count;
          h << "," << shortestText(count / n);
        }
        h << "\n";
      }
    }
    h.close();
    hist_gp << grid.margins(row, col) << "set xlabel " << quoted("log_{10} " + title) << "\n"
            << "set ylabel " << (col == 0 ? "'fraction of runs'" : "''") << "\n"
            << (q == 0 ? "" : "unset key\n") << "set boxwidth " << kDecadesPerBin << "\nplot ";
    for (std::size_t e = 0; e < ne; ++e)
      hist_gp << (e ? ", " : "") << "'" << file << "' skip 1 using 1:" << 2 + e << " with boxes lc rgb '"
              << kColors[e % kColors.size()] << "' title " << quoted(mc.emulations[e]);
    hist_gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  hist_gp << "unset multiplot\n";
  TextFile hist(dir / "montecarlo_histograms.gp");
  hist << hist_gp.str();
  hist.close();
}

std::string hex(std::uint64_t x) {
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << x;
  return s.str();
}

}  // namespace

void writeMonteCarloReport(const MonteCarlo& mc, std::span<const MonteCarloRun> runs,
                           std::span<const std::string> overrides, const fs::path& dir,
                           const ReportOptions& options, const MonteCarloPart* part) {
  if (runs.empty()) throw std::runtime_error("Monte Carlo report: no runs");
  const fs::path partial = dir.string() + ".partial";
  fs::remove_all(partial);
  fs::create_directories(partial);
  writeRuns(mc, runs, partial / "runs.csv");
  if (part) {
    nlohmann::ordered_json j;
    j["montecarlo"] = fs::weakly_canonical(fs::absolute(mc.file)).string();
    j["overrides"] = std::vector<std::string>(overrides.begin(), overrides.end());
    j["fingerprint"] = hex(mc.fingerprint);
    j["runs_in_campaign"] = mc.runs;
    j["shard"] = part->shard;
    j["shards"] = part->shards;
    j["runs"] = part->runs;
    TextFile f(partial / kPartFile);
    f << j.dump(2) << "\n";
    f.close();
  } else {
    if (static_cast<int>(runs.size()) != mc.runs)
      throw std::runtime_error("Monte Carlo report: " + std::to_string(runs.size()) + " runs of " +
                               std::to_string(mc.runs));
    writeStatistics(mc, runs, partial);
    fs::create_directories(partial / "figures");
    writeFigures(mc, runs, partial / "figures");
    if (options.figures) runFigureScripts(partial / "figures", options);
  }
  experiment_detail::replaceDirectory(partial, dir);
}

std::vector<MonteCarloRun> readMonteCarloRuns(const MonteCarlo& mc, const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv.string());
  std::string line;
  const std::string expected = header(mc);
  if (!std::getline(in, line) || line != expected)
    throw std::runtime_error(csv.string() + ":1: the header is not this campaign's runs.csv (expected '" +
                             expected + "')");
  const std::size_t nd = drawnColumns(mc).size(), ne = mc.emulations.size(), nv = mc.value_keys.size();
  std::vector<MonteCarloRun> out;
  for (int row = 2; std::getline(in, line); ++row) {
    const auto fail = [&](const std::string& what) {
      return std::runtime_error(csv.string() + ":" + std::to_string(row) + ": " + what);
    };
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (cells.size() != 3 + nd + ne * nv + 1)
      throw fail("has " + std::to_string(cells.size()) + " cells, expected " +
                 std::to_string(3 + nd + ne * nv + 1));
    const auto number = [&](const std::string& text) {
      double x = 0.0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
      if (error != std::errc() || end != text.data() + text.size())
        throw fail("'" + text + "' is not a number");
      return x;
    };
    const auto integer = [&](const std::string& text) {
      std::uint64_t x = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
      if (error != std::errc() || end != text.data() + text.size())
        throw fail("'" + text + "' is not a count");
      return x;
    };
    MonteCarloRun r;
    r.draw.run = static_cast<int>(integer(cells[0]));
    r.draw.set = static_cast<int>(integer(cells[1]));
    r.draw.sensor_seed = integer(cells[2]);
    std::size_t c = 3;
    for (std::size_t k = 0; k < nd; ++k) r.draw.values.push_back(number(cells[c++]));
    for (std::size_t e = 0; e < ne; ++e) {
      EmulationResult er;
      er.values.resize(nv);
      for (std::size_t q = 0; q < nv; ++q, ++c)
        if (!cells[c].empty()) er.values[q] = number(cells[c]);
      for (std::size_t q = 0; q < mc.errors; ++q)
        if (!er.values[q]) throw fail("has no " + column(mc, e, q));
      r.results.push_back(std::move(er));
    }
    r.limits = static_cast<int>(integer(cells[c]));
    out.push_back(std::move(r));
  }
  return out;
}

int mergeMonteCarloParts(std::span<const fs::path> parts, const fs::path& out, const ReportOptions& options) {
  if (parts.empty()) throw std::runtime_error("merge: no parts given");
  std::optional<MonteCarlo> mc;
  std::string fingerprint;
  std::map<int, MonteCarloRun> runs;
  for (const fs::path& dir : parts) {
    const fs::path file = dir / kPartFile;
    std::ifstream in(file);
    if (!in) throw std::runtime_error("merge: " + file.string() + " not found (not a part of a campaign)");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("merge: " + file.string() + ": " + e.what());
    }
    if (!mc) {
      const auto overrides = j.at("overrides").get<std::vector<std::string>>();
      mc = loadMonteCarlo(j.at("montecarlo").get<std::string>(), overrides);
      fingerprint = hex(mc->fingerprint);
      if (j.at("fingerprint").get<std::string>() != fingerprint)
        throw std::runtime_error("merge: " + file.string() + ": " + j.at("montecarlo").get<std::string>() +
                                 " or its campaign changed since the part was run");
    } else if (j.at("fingerprint").get<std::string>() != fingerprint) {
      throw std::runtime_error("merge: " + file.string() + " is a part of another campaign than " +
                               (parts[0] / kPartFile).string());
    }
    for (MonteCarloRun& r : readMonteCarloRuns(*mc, dir / "runs.csv")) {
      if (r.draw.run < 1 || r.draw.run > mc->runs)
        throw std::runtime_error("merge: " + dir.string() + " has run " + std::to_string(r.draw.run) +
                                 ", not in 1.." + std::to_string(mc->runs));
      const int k = r.draw.run;
      if (!runs.emplace(k, std::move(r)).second)
        throw std::runtime_error("merge: run " + std::to_string(k) + " is in two parts (" + dir.string() +
                                 ")");
    }
  }
  std::vector<int> missing;
  for (int k = 1; k <= mc->runs; ++k)
    if (!runs.contains(k)) missing.push_back(k);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i)
      list += (i ? ", " : "") + std::to_string(missing[i]);
    throw std::runtime_error("merge: " + std::to_string(missing.size()) + " runs are in no part: " + list +
                             (missing.size() > 10 ? ", ..." : ""));
  }
  std::vector<MonteCarloRun> all;
  all.reserve(runs.size());
  for (auto& [k, r] : runs) all.push_back(std::move(r));
  writeMonteCarloReport(*mc, all, {}, out, options);
  return mc->runs;
}

}  // namespace freefloat
