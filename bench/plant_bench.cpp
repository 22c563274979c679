// The plant layer's overhead: Plant::dynamics(x, u) (drives, friction, sensor springs,
// thrusters, then ABA) beside the engine's ABA alone on the same model and state
// (docs/benchmarks.md, "Plant").
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"

namespace ff = freefloat;

namespace {

std::string modelPath(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/models/" + file; }

struct Case {
  ff::Plant plant;
  ff::VectorX x, u, tau;
};

Case makeCase(ff::PlantDescription d) {
  Case c{ff::Plant(std::move(d)), {}, {}, {}};
  const ff::Model& m = c.plant.model();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ff::VectorX q = ff::randomConfiguration(m, rng);
  for (int i = 1; i < m.nbodies(); ++i)  // sensor deflections of sensor size
    if (m.joint(i).compliance) q[m.joint(i).idx_q] *= 1e-4;
  c.x.resize(m.nq() + m.nv());
  c.x << q, ff::VectorX::NullaryExpr(m.nv(), [&] { return unit(rng); });
  c.u = ff::VectorX::NullaryExpr(c.plant.nu(), [&] { return 5.0 * unit(rng); });
  c.tau = ff::VectorX::NullaryExpr(m.nv(), [&] { return unit(rng); });
  return c;
}

void registerCase(const std::string& key, ff::PlantDescription d) {
  auto* c = new Case(makeCase(std::move(d)));  // lives as long as the program
  const ff::Model& m = c->plant.model();
  benchmark::RegisterBenchmark((key + "/aba").c_str(), [c, &m](benchmark::State& st) {
    ff::Data data(m);
    for (auto _ : st) {
      benchmark::DoNotOptimize(ff::aba(m, data, c->x.head(m.nq()), c->x.tail(m.nv()), c->tau).data());
      benchmark::ClobberMemory();
    }
  })->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark((key + "/plant_dynamics").c_str(), [c](benchmark::State& st) {
    ff::VectorX xdot(c->x.size());
    for (auto _ : st) {
      c->plant.dynamics(c->x, c->u, xdot);
      benchmark::DoNotOptimize(xdot.data());
      benchmark::ClobberMemory();
    }
  })->Unit(benchmark::kNanosecond);
}

}  // namespace

int main(int argc, char** argv) {
  registerCase("planar11", ff::loadPlantFile(modelPath("planar_testbed.yaml")));
  registerCase("spatial19", ff::loadPlantFile(modelPath("spatial_testbed.yaml")));
  registerCase("planar_sr8", ff::loadPlantFile(modelPath("planar_space_robot.yaml")));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
