// Campaign throughput, simulated s per wall s: one set of each shipped campaign, every run of
// it (the planar campaign's seven, the spatial testbed's three), over a short fixed duration
// (docs/benchmarks.md, "Campaigns"). One thread: the campaigns scale with --jobs.
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/experiment/spatial_campaign.hpp"

namespace ff = freefloat;

namespace {

std::string experimentPath(const char* file) {
  return std::string(FREEFLOAT_SOURCE_DIR) + "/experiments/" + file;
}

// Set 1 of each: the planar arm-A sines (the sensor's stiff mode sets DOPRI5's step), the
// spatial arm-all sines. 1 s per run: past the start, short enough to repeat.
const std::vector<std::string> kOverrides{"duration=1"};

void planarSet1(benchmark::State& st) {
  ff::PlanarCampaign c = ff::loadPlanarCampaign(experimentPath("planar_campaign.yaml"), kOverrides);
  c.sets.resize(1);
  double simulated = 0.0;
  for (auto _ : st) simulated += ff::runPlanarCampaign(c, 1, {}).simulated;
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(planarSet1)->Unit(benchmark::kMillisecond)->UseRealTime();

void spatialSet1(benchmark::State& st) {
  ff::SpatialCampaign c = ff::loadSpatialCampaign(experimentPath("spatial_campaign.yaml"), kOverrides);
  c.sets.resize(1);
  double simulated = 0.0;
  for (auto _ : st) simulated += ff::runSpatialCampaign(c, 1).simulated;
  st.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(spatialSet1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
