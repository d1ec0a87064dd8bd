// The time integrators and the wall drag (engine/stages/integrate.cpp, wall_forces.cpp).
#include <doctest/doctest.h>

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/stages/guards.hpp"
#include "support/scenes.hpp"

using namespace sph;
using engine::Vec;

namespace {
// A 2D drop (R = 0.5 mm, 314 particles) without viscosity, set oscillating in mode 2 by the
// potential flow v = A (x, −y), |v|max = A R = 0.046 m/s: a deformation of about 5% of R. Its
// Rayleigh period is 2π/√(6σ/(ρR³)) = 3.4 ms. Without δ-SPH and the shift, which the scene has
// on by default and neither of which conserves energy: with them the total energy falls by 0.64
// of the initial kinetic energy in 3 periods (measured 2026-12-21). A ';' in the test's name kept
// it out of ctest until then, so its failure went unseen.
engine::Simulation<2> oscillating_drop(const char* integrator, const char* cfl) {
  auto setup = test::relaxed_scene<2>(
      "still-drop", {{"nu", "0"}, {"delta_sph", "0"}, {"shifting", "0"}, {"integrator", integrator}, {"cfl", cfl}});
  const double A = 93.0;  // 1/s
  for (std::size_t i = 0; i < setup.particles.size(); ++i) {
    const auto& x = setup.particles.position[i];
    setup.particles.velocity[i] = setup.particles.velocity_previous[i] = A * Vec<2>(x[0], -x[1]);
  }
  return engine::Simulation<2>(std::move(setup.particles), setup.model);
}

// Total energy drift over `periods` Rayleigh periods, relative to the initial kinetic energy,
// or NaN if the run failed.
double energy_drift(const char* integrator, const char* cfl, int periods) {
  auto sim = oscillating_drop(integrator, cfl);
  const auto e0 = engine::energy(sim);
  try {
    test::run_until(sim, periods * 3.4e-3);
  } catch (const engine::NumericalFailure&) {
    return std::nan("");
  }
  return (engine::energy(sim).total() - e0.total()) / e0.kinetic;
}
}  // namespace

TEST_CASE("energy: kick-drift-kick conserves it on an undamped oscillating drop, and Verlet does not") {
  // Kinetic + Tait internal + cohesion pair potential is conserved by the semi-discrete equations
  // (continuity density, symmetric pressure, pairwise cohesion), so any drift is the integrator's.
  // Measured: kick-drift-kick drifts by ~1e-3 of the initial kinetic energy over 3 periods at
  // cfl 0.2 (5e-3 at cfl 0.4; −1.4e-4 on 2026-12-21); 2% leaves room for particle-noise
  // differences between machines,
  // while a first-order density update, the scheme's natural mistake, gains ~10 within 3 periods.
  const double kdk = energy_drift("kdk", "0.2", 3);
  const double verlet = energy_drift("verlet", "0.2", 3);
  MESSAGE("energy drift over 3 periods / initial kinetic energy: kdk " << kdk << ", verlet " << verlet);
  CHECK(std::abs(kdk) < 0.02);
  // Verlet with the corrector every 40 steps gains energy (MODEL.md pitfalls; measured ×3 within 3
  // periods, growing exponentially; ×16 on 2026-12-21): the reason kick-drift-kick is the default.
  CHECK((std::isnan(verlet) || verlet > 10 * std::abs(kdk)));
}

namespace {
struct Slide {
  double speed;    // horizontal centre-of-mass speed at the end, m/s
  bool failed;
  double max_drag; // largest wall drag rate λ seen at the first step, 1/s
};
// A 2D drop sliding at 0.2 m/s along a wall of viscosity ν' for 0.1 ms (dt = 0: adaptive).
Slide slide(const char* drag, const char* nu_wall, double dt) {
  auto setup = test::relaxed_scene<2>("drop-on-wall", {{"wall_drag", drag}, {"nu_wall", nu_wall},
                                                      {"dt", fmt::format("{:.6e}", dt)}, {"gravity", "0"}});
  for (std::size_t i = 0; i < setup.particles.size(); ++i)
    if (setup.particles.kind[i] == engine::Kind::Fluid)
      setup.particles.velocity[i] = setup.particles.velocity_previous[i] = Vec<2>(0.2, -0.05);
  engine::Simulation<2> sim(std::move(setup.particles), setup.model);
  sim.step();
  const auto& rate = sim.derivatives().drag_rate;
  const double max_drag = *std::max_element(rate.begin(), rate.end());
  try {
    test::run_until(sim, 1e-4);
  } catch (const engine::NumericalFailure&) {
    return {std::nan(""), true, max_drag};
  }
  const double v = engine::fluid_momentum(sim.particles())[0] / engine::fluid_mass(sim.particles());
  return {v, !std::isfinite(v) || std::abs(v) > 10.0, max_drag};
}
}  // namespace

TEST_CASE("wall drag: explicit blows up above its stability limit, implicit does not: they agree at small dt") {
  // With ν' = 1 m²/s the wall drag is the stiffest term. The explicit drag enters each half kick
  // of the kick-drift-kick step as v ← v (1 − λΔt/2): stable while λ_max Δt < 4. λ_max is read
  // off the implicit run (the same λ, applied exactly).
  const double lambda = slide("implicit", "1", 0.0).max_drag;
  REQUIRE(lambda > 0.0);
  const double limit = 4.0 / lambda;
  MESSAGE("largest wall drag rate " << lambda << " 1/s: explicit stability limit " << limit << " s");
  const Slide explicit_big = slide("explicit", "1", 2.0 * limit);
  const Slide implicit_big = slide("implicit", "1", 2.0 * limit);
  CHECK(explicit_big.failed);
  CHECK_FALSE(implicit_big.failed);
  // Well inside the limit both forms integrate the same ODE, and agree.
  const Slide explicit_small = slide("explicit", "1", 0.25 * limit);
  const Slide implicit_small = slide("implicit", "1", 0.25 * limit);
  const Slide frictionless = slide("implicit", "0", 0.25 * limit);
  REQUIRE_FALSE(explicit_small.failed);
  const double slowing = frictionless.speed - implicit_small.speed;
  MESSAGE("slide speed after 0.1 ms: explicit " << explicit_small.speed << ", implicit " << implicit_small.speed
                                                << ", implicit at 8x that step " << implicit_big.speed
                                                << ", frictionless " << frictionless.speed);
  // The friction is felt: against a frictionless wall the drop has slowed by 3.7% (measured) in
  // 0.1 ms, the stopped bottom layer holding the rest back through ν only; require 2% ...
  CHECK(slowing > 0.02 * frictionless.speed);
  // ... the two forms agree to 1% of that slowing where both are accurate ...
  CHECK(std::abs(explicit_small.speed - implicit_small.speed) < 0.01 * slowing);
  // ... and the implicit drag at 8x the step stays close: exact per step, only the splitting errs.
  CHECK(std::abs(implicit_big.speed - implicit_small.speed) < 0.05 * slowing);
}
