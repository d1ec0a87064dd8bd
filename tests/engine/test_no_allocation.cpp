// A step allocates no memory from the C++ heap once the run is warm: the stages write into
// storage sized at set-up, and a neighbour rebuild reuses its workspace and the list's capacity.
// Counted by replacing the global operator new for this test binary (a counter, otherwise
// malloc); what oneTBB allocates with malloc directly is not seen.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "engine/simulation.hpp"
#include "support/scenes.hpp"

namespace {
std::atomic<long> heap_allocations{0};
}
// Break here in a debugger to see who allocates.
extern "C" [[gnu::noinline]] void sphdrop_counted_allocation() { asm volatile(""); }

void* operator new(std::size_t size) {
  heap_allocations.fetch_add(1, std::memory_order_relaxed);
  sphdrop_counted_allocation();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  heap_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace sph {

TEST_CASE_TEMPLATE("a step that does not rebuild allocates nothing (impact, every stage)", V, engine::Vec<2>,
                   engine::Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  // The impact with adhesion and ρ̃ diagnostics: every stage of the graph is in it.
  auto setup = test::relaxed_scene<D>("impact", {{"dx", D == 2 ? "0.1e-3" : "0.2e-3"}, {"adhesion", "0.3"},
                                               {"tension_diagnostics", "true"}});
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  for (int s = 0; s < 50; ++s) sim.step();
  long plain_steps = 0, allocations_in_plain_steps = 0;
  for (int s = 0; s < 300; ++s) {
    const std::size_t rebuilds = sim.rebuilds();
    const long before = heap_allocations.load();
    sim.step();
    if (sim.rebuilds() == rebuilds) ++plain_steps, allocations_in_plain_steps += heap_allocations.load() - before;
  }
  REQUIRE(plain_steps > 100);
  CHECK(allocations_in_plain_steps == 0);
}

TEST_CASE_TEMPLATE("a warm neighbour rebuild allocates nothing (a drop resting on the wall, rebuilt every step)", V,
                   engine::Vec<2>, engine::Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  // skin = 0 rebuilds every step; a resting drop keeps its neighbour counts, so once the
  // workspace has seen them no rebuild needs more room. (A spreading impact can still grow a
  // block's list past its high-water mark: std::vector then doubles it.)
  auto setup = test::relaxed_scene<D>("drop-on-wall", {{"skin", "0"}});
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  for (int s = 0; s < 100; ++s) sim.step();
  const std::size_t rebuilds_before = sim.rebuilds();
  const long before = heap_allocations.load();
  for (int s = 0; s < 50; ++s) sim.step();
  const long allocations = heap_allocations.load() - before;
  REQUIRE(sim.rebuilds() == rebuilds_before + 50);
  CHECK(allocations == 0);
}

}  // namespace sph
