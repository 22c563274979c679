// A user of the installed package, built without -march=native: loads the shipped spatial SR
// on a free-flyer root (freefloat::io), runs ABA at the neutral configuration under a known
// torque and checks that RNEA gives the torque back; then loads a shipped scenario and runs it
// briefly (freefloat::scenario, freefloat::sim). Exit 0 when all agree, 1 otherwise.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "freefloat/sim/simulation.hpp"

// The package fixes Eigen's alignment to what the libraries were built with (docs/install.md);
// without it, objects allocated on one side and freed on the other corrupt the heap.
static_assert(EIGEN_MAX_ALIGN_BYTES == 64 && EIGEN_MAX_STATIC_ALIGN_BYTES == 64,
              "freefloat::multibody should carry EIGEN_MAX_ALIGN_BYTES=64, EIGEN_MAX_STATIC_ALIGN_BYTES=64");

int main() {
  using namespace freefloat;
  try {
    const std::filesystem::path data = FREEFLOAT_DATA_DIR;
    const Model model =
        loadUrdf((data / "models" / "space_robot_spatial.urdf").string(), {.root = RootJoint::FreeFlyer});
    Data d(model);
    const VectorX q = model.neutralConfiguration();
    VectorX v(model.nv()), tau(model.nv());
    for (int i = 0; i < model.nv(); ++i) {
      v[i] = 0.01 * (i + 1);
      tau[i] = (i % 2 == 0 ? 0.3 : -0.2) * (i + 1);
    }
    const VectorX qdd = aba(model, d, q, v, tau);
    const VectorX back = rnea(model, d, q, v, qdd);
    const double error = (back - tau).cwiseAbs().maxCoeff();
    std::printf("consumer: %s: nq %d, nv %d; |rnea(q, v, aba(q, v, tau)) - tau| = %.3g (Eigen: %s)\n",
                "space_robot_spatial.urdf", model.nq(), model.nv(), error, Eigen::SimdInstructionSetsInUse());
    if (!(error < 1e-9)) {
      std::fprintf(stderr, "consumer: ABA and RNEA disagree by %g (> 1e-9)\n", error);
      return 1;
    }

    const std::vector<std::string> overrides{"simulation.duration=0.05"};
    const Scenario scenario = loadScenario(data / "scenarios" / "planar_space_robot.yaml", overrides);
    Simulation simulation(scenario.plant, scenario.run, scenario.instruments);
    const RunSummary summary = simulation.run();
    std::printf("consumer: scenario '%s': %ld ticks, %.3g simulated s\n", scenario.name.c_str(),
                summary.ticks, summary.simulated);
    if (summary.ticks <= 0 || !simulation.q().allFinite()) {
      std::fprintf(stderr, "consumer: the scenario did not run\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
