// advance() does not allocate once it has seen a system of that size: a control loop can call
// it every period. This executable replaces the global allocator to count calls (as
// tests/multibody/no_allocation_test.cpp).
#include <gtest/gtest.h>

#include "allocation_counter.hpp"

#include "test_systems.hpp"

namespace freefloat {
namespace {

TEST(NoAllocation, AdvanceRunsOnPreallocatedWorkspaces) {
  for (IntegratorKind kind :
       {IntegratorKind::RungeKutta4, IntegratorKind::DormandPrince5, IntegratorKind::Rosenbrock2}) {
    for (unsigned seed : {1u, 2u}) {  // free-flyer root, planar and sprung joints
      test::MultibodySystem system(test::floatingTree(seed));
      std::mt19937 rng(seed);
      VectorX q = randomConfiguration(system.model(), rng);
      VectorX v = VectorX::Constant(system.model().nv(), 0.1);
      auto integrator = test::make(kind, 2.5e-4, 1e-6, 1e-6);
      integrator->advance(system, 0.0, 1e-3, q, v);  // sizes the workspace
      const long before = test::allocationCount();
      for (int i = 1; i <= 50; ++i) integrator->advance(system, i * 1e-3, (i + 1) * 1e-3, q, v);
      const long after = test::allocationCount();
      EXPECT_EQ(after - before, 0) << toString(kind) << ", tree seed " << seed;
      EXPECT_GT(integrator->stats().steps, 50) << toString(kind);  // it did integrate
    }
  }
}

}  // namespace
}  // namespace freefloat
