// A control loop can run the plant without allocating: after the first period, integrating
// the testbeds (drives, sensor, thrusters) and sampling their instruments make no call to
// operator new. This executable replaces the global allocator to count calls.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "freefloat/integrate/integrator.hpp"
#include "freefloat/plant/instruments.hpp"
#include "freefloat/sensing/mini40.hpp"
#include "plant_support.hpp"

namespace freefloat {
namespace {

TEST(PlantNoAllocation, IntegratingAndSamplingRunOnPreallocatedWorkspaces) {
  for (PlantDescription d : {test::planarTestbedDescription(), test::spatialTestbedDescription()}) {
    Plant plant(std::move(d));
    InstrumentsDescription desc = test::planarTestbedInstruments();
    if (plant.model().nv() != 11) desc.encoders.clear();  // the planar set only fits the planar testbed
    desc.wrench = typicalWrenchImperfections(kMini40SI40_2);
    desc.wrench.channels.latency_samples = 3;
    desc.gauge = GaugePathSpec{GaugeCalibration::mini40(), typicalGaugeImperfections()};
    Instruments instruments(plant, desc);
    for (IntegratorKind kind :
         {IntegratorKind::RungeKutta4, IntegratorKind::DormandPrince5, IntegratorKind::Rosenbrock2}) {
      auto integrator = makeIntegrator({.kind = kind, .step = 2.5e-4});
      VectorX q = plant.model().neutralConfiguration(), v = VectorX::Zero(plant.model().nv());
      VectorX u = VectorX::Constant(plant.nu(), 1.0);
      Measurement m;
      plant.setInput(u);
      integrator->advance(plant, 0.0, 1e-3, q, v);  // sizes every workspace
      instruments.sample(plant, 1e-3, q, v, m);
      const long before = test::allocationCount();
      for (int k = 1; k <= 20; ++k) {
        u[0] = 0.1 * k;
        plant.setInput(u);
        integrator->advance(plant, k * 1e-3, (k + 1) * 1e-3, q, v);
        instruments.sample(plant, (k + 1) * 1e-3, q, v, m);
      }
      EXPECT_EQ(test::allocationCount() - before, 0) << plant.model().name() << " " << toString(kind);
      EXPECT_GT(m.wrench.norm(), 0.0);
    }
  }
}

}  // namespace
}  // namespace freefloat
