// Scene lattice (scenarios/scenes/lattice.cpp): the paper's kernel claim. Under compression the
// cubic B-spline pairs particles up, the modified quintic does not; under tension the modified
// quintic clumps (its d²W/dr² > 0 everywhere: Swegle's criterion), which is why the cohesion
// uses another kernel with a longer smoothing length.
#include <doctest/doctest.h>

#include "scenarios/probes/lattice_probe.hpp"
#include "support/scenes.hpp"

using namespace sph;

namespace {
// The smallest interior pair distance over dx, and the largest fraction of clumped particles
// (a neighbour closer than dx/2), over 1 ms of a 30 × 30 block in 2D.
std::pair<double, double> clumping(const std::string& kernel, const std::string& strain, const std::string& h_over_dx) {
  auto setup = test::build_scene<2>("lattice", {{"kernel", kernel}, {"strain", strain}, {"h_over_dx", h_over_dx},
                                                {"d0", "3e-3"}, {"t_end", "1e-3"}});
  engine::Simulation<2> sim(std::move(setup.particles), setup.model);
  auto& probe = *setup.analyzers.front();
  for (int k = 0; k <= 20; ++k) {
    test::run_until(sim, k * 0.05e-3);
    probe.sample(sim);
  }
  const auto& rows = dynamic_cast<scenarios::LatticeProbe<2>&>(probe).rows();
  double closest = 1e30, clumped = 0.0;
  for (const auto& r : rows) closest = std::min(closest, r.min_pair_distance_over_dx), clumped = std::max(clumped, r.clumped_fraction);
  return {closest, clumped};
}
}  // namespace

TEST_CASE("lattice under 1% compression: the cubic B-spline pairs particles, the modified quintic does not") {
  // Measured (2D, jitter 0.1 dx, 1 ms ≈ 800 steps): at h/dx = 1.3 the cubic's closest pair falls to
  // 0.05 dx with 27% of particles clumped, the modified quintic's stays at 0.74 dx with none; at
  // h/dx = 2 the cubic clumps 70%. The jitter alone starts pairs at 0.8 dx, so 0.5 dx separates
  // the two behaviours with a wide margin either side.
  for (const char* h : {"1.3", "2"}) {
    CAPTURE(h);
    const auto [quintic_min, quintic_clumped] = clumping("quintic-mod", "-0.01", h);
    const auto [cubic_min, cubic_clumped] = clumping("cubic", "-0.01", h);
    CHECK(quintic_min > 0.5);
    CHECK(quintic_clumped == 0.0);
    CHECK(cubic_min < 0.2);
    CHECK(cubic_clumped > 0.1);
  }
}

TEST_CASE("lattice under 1% tension: the modified quintic clumps (the tensile instability)") {
  const auto [quintic_min, quintic_clumped] = clumping("quintic-mod", "0.01", "2");
  MESSAGE("modified quintic in tension: closest pair " << quintic_min << " dx, " << quintic_clumped << " clumped");
  CHECK(quintic_min < 0.5);
  CHECK(quintic_clumped > 0.01);
}
