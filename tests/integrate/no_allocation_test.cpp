// advance() does not allocate once it has seen a system of that size: a control loop can call
// it every period. This executable replaces the global allocator to count calls (as
// tests/multibody/no_allocation_test.cpp).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_systems.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (n + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) { return operator new(n, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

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
      const long before = g_allocations.load();
      for (int i = 1; i <= 50; ++i) integrator->advance(system, i * 1e-3, (i + 1) * 1e-3, q, v);
      const long after = g_allocations.load();
      EXPECT_EQ(after - before, 0) << toString(kind) << ", tree seed " << seed;
      EXPECT_GT(integrator->stats().steps, 50) << toString(kind);  // it did integrate
    }
  }
}

TEST(NoAllocation, TheCounterSeesAnAllocation) {
  // Guards the test above against a counter that never counts.
  const long before = g_allocations.load();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace freefloat
