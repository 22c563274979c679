#include "freefloat/experiment/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "freefloat/io/number_text.hpp"
#include "parallel_sets.hpp"

namespace freefloat {

namespace {

// The streams a run draws from, apart from the variables' (named by their keys).
constexpr std::uint64_t kSetStream = 0x5e7;
constexpr std::uint64_t kSensorStream = 0x5e45;

ConfigNode& keyNode(ConfigNode& root, const DrawnKey& k) {
  ConfigNode* node = &root;
  for (const std::string& key : k.keys) {
    node = node->find(key);
    if (node == nullptr) throw std::logic_error("drawn key '" + k.path + "' vanished from the campaign");
  }
  return k.index ? node->items.at(*k.index) : *node;
}

}  // namespace

MonteCarloDraw drawRun(const MonteCarlo& mc, int run) {
  if (run < 1 || run > mc.runs)
    throw std::out_of_range("run " + std::to_string(run) + " is not in 1.." + std::to_string(mc.runs));
  MonteCarloDraw d;
  d.run = run;
  const auto r = static_cast<std::uint64_t>(run);
  const auto pick = static_cast<std::size_t>(uniformOpen(streamSeed(mc.seed, r, kSetStream)) *
                                             static_cast<double>(mc.sets.size()));
  d.set = mc.sets[std::min(pick, mc.sets.size() - 1)];
  d.sensor_seed = streamSeed(mc.seed, r, kSensorStream);
  for (const MonteCarloVariable& v : mc.variables)
    for (const DrawnKey& k : v.keys) {
      // A group draws once, from its name's stream; a key alone from its own path's.
      const std::uint64_t stream = nameHash(v.shared ? "group:" + v.name : k.path);
      const double x = v.distribution.quantile(uniformOpen(streamSeed(mc.seed, r, stream)));
      d.values.push_back(v.whole ? std::round(x) : x);
    }
  return d;
}

std::vector<std::string> drawnColumns(const MonteCarlo& mc) {
  std::vector<std::string> out;
  for (const MonteCarloVariable& v : mc.variables)
    for (const DrawnKey& k : v.keys) out.push_back(k.path);
  return out;
}

ConfigNode runCampaignRoot(const MonteCarlo& mc, const MonteCarloDraw& draw) {
  ConfigNode root = mc.campaign_root;
  std::size_t i = 0;
  for (const MonteCarloVariable& v : mc.variables)
    for (const DrawnKey& k : v.keys) keyNode(root, k).scalar = shortestText(draw.values.at(i++));
  return root;
}

namespace {

PlanarCampaign planarCampaign(const MonteCarlo& mc, const MonteCarloDraw& draw) {
  PlanarCampaign c = interpretPlanarCampaign(runCampaignRoot(mc, draw), mc.campaign_file);
  c.sensor_seed = draw.sensor_seed;
  return c;
}

const ExcitationSet& findSet(const std::vector<ExcitationSet>& sets, int number) {
  const auto it =
      std::find_if(sets.begin(), sets.end(), [&](const ExcitationSet& s) { return s.number == number; });
  if (it == sets.end()) throw std::runtime_error("no set " + std::to_string(number));
  return *it;
}

void runPlanarEmulations(const MonteCarlo& mc, MonteCarloRun& out) {
  const PlanarCampaign c = planarCampaign(mc, out.draw);
  const ExcitationSet& set = findSet(c.sets, out.draw.set);
  const SrTrajectory at = runPlanar(c, set, PlanarRun::AT);
  out.limits = static_cast<int>(at.limit_events.size());
  for (const std::string& name : mc.emulations) {
    const PlanarRun e = *planarRun(name);
    const SrTrajectory t = runPlanar(c, set, e);
    // In HIL the platform supplies the reference's thrusts: no added mass to identify.
    const bool hil = e == PlanarRun::HilAt || e == PlanarRun::HilMt || e == PlanarRun::HilMt2;
    const EmulationQuality q = emulationQuality(t, at, !hil);
    EmulationResult r;
    for (double x : values(compare(t, at))) r.values.emplace_back(x);
    r.values.insert(r.values.end(), {q.dr_frac, q.dpsi_frac, q.dtheta_frac});
    out.results.push_back(std::move(r));
    out.limits += static_cast<int>(t.limit_events.size());
  }
}

void runSpatialEmulations(const MonteCarlo& mc, MonteCarloRun& out) {
  const SpatialCampaign c = interpretSpatialCampaign(runCampaignRoot(mc, out.draw), mc.campaign_file);
  const ExcitationSet& set = findSet(c.sets, out.draw.set);
  const SpatialTrajectory free = runSpatial(c, set, SpatialRun::Free);
  const SpatialMetrics own = motion(free);
  out.limits = static_cast<int>(free.limit_events.size());
  for (const std::string& name : mc.emulations) {
    const SpatialTrajectory t = runSpatial(c, set, name == "FF-TJ" ? SpatialRun::FfTj : SpatialRun::FfOs);
    const SpatialMetrics m = compare(t, free);
    EmulationResult r;
    for (double x : values(m)) r.values.emplace_back(x);
    r.values.insert(r.values.end(),
                    {excursionFraction(m.pos_rms, own.pos_rms), excursionFraction(m.euler_rms, own.euler_rms),
                     excursionFraction(m.joint_rms, own.joint_rms)});
    out.results.push_back(std::move(r));
    out.limits += static_cast<int>(t.limit_events.size());
  }
}

}  // namespace

std::optional<PlanarRun> planarRun(const std::string& name) {
  for (PlanarRun r : kComparedRuns)
    if (name == runKey(r)) return r;
  return std::nullopt;
}

void checkRunCampaign(const MonteCarlo& mc, const MonteCarloDraw& draw) {
  if (mc.kind == MonteCarloKind::Planar)
    static_cast<void>(planarCampaign(mc, draw));
  else
    static_cast<void>(interpretSpatialCampaign(runCampaignRoot(mc, draw), mc.campaign_file));
}

MonteCarloRun runMonteCarloRun(const MonteCarlo& mc, int run) {
  MonteCarloRun out;
  out.draw = drawRun(mc, run);
  if (mc.kind == MonteCarloKind::Planar)
    runPlanarEmulations(mc, out);
  else
    runSpatialEmulations(mc, out);
  return out;
}

std::vector<MonteCarloRun> runMonteCarlo(const MonteCarlo& mc, std::span<const int> runs, int jobs,
                                         const std::function<void(int, int)>& progress) {
  std::vector<MonteCarloRun> out(runs.size());
  runSetsInParallel(
      static_cast<int>(runs.size()), jobs,
      [&](int i) {
        out[static_cast<std::size_t>(i)] = runMonteCarloRun(mc, runs[static_cast<std::size_t>(i)]);
      },
      [&](int i) { return "run " + std::to_string(runs[static_cast<std::size_t>(i)]); }, progress);
  return out;
}

std::vector<int> shardRuns(int runs, int shard, int shards) {
  if (shards < 1 || shard < 1 || shard > shards)
    throw std::invalid_argument("shard " + std::to_string(shard) + "/" + std::to_string(shards) +
                                ": expected i/N with 1 <= i <= N");
  std::vector<int> out;
  for (int k = shard; k <= runs; k += shards) out.push_back(k);
  return out;
}

}  // namespace freefloat
