#pragma once
// Replaces the global allocator to count its calls. Include it in exactly one source file of
// a test executable of its own: the replacement applies to the whole program, and the guard
// test below runs in each such executable.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace freefloat::test {
inline std::atomic<long> g_allocations{0};
// Per thread too: a loop-side call is checked while other threads (a bus thread, an emulator)
// allocate as they please.
inline thread_local long t_allocations = 0;
/// Calls of operator new so far in this program.
inline long allocationCount() { return g_allocations.load(std::memory_order_relaxed); }
/// Calls of operator new so far on the calling thread.
inline long threadAllocationCount() { return t_allocations; }
}  // namespace freefloat::test

void* operator new(std::size_t n) {
  freefloat::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++freefloat::test::t_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  freefloat::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++freefloat::test::t_allocations;
  const auto a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (n + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) { return operator new(n, al); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): every allocation must
// come from the same malloc that the replaced operator delete frees into.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  freefloat::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++freefloat::test::t_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  freefloat::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++freefloat::test::t_allocations;
  const auto a = static_cast<std::size_t>(al);
  return std::aligned_alloc(a, (n + a - 1) / a * a);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t& t) noexcept {
  return operator new(n, al, t);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

// Guards every no-allocation test of the executable against a counter that never counts.
TEST(AllocationCounter, SeesAnAllocation) {
  const long before = freefloat::test::allocationCount();
  const long before_here = freefloat::test::threadAllocationCount();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(freefloat::test::allocationCount() - before, 2);
  EXPECT_GE(freefloat::test::threadAllocationCount() - before_here, 2);
}
