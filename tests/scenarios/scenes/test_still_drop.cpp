// Scene still-drop (scenarios/scenes/still_drop.cpp): a drop at rest stays at rest and round.
#include <doctest/doctest.h>

#include <numbers>

#include "engine/diagnostics.hpp"
#include "scenarios/probes/drop_probe.hpp"
#include "support/scenes.hpp"

using namespace sph;

TEST_CASE_TEMPLATE("still-drop stays at rest, centred and round", V, engine::Vec<2>, engine::Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  auto setup = test::relaxed_scene<D>("still-drop", {{"t_end", "2e-3"}});
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  scenarios::DropProbe<D> probe;
  probe.sample(sim);
  for (int k = 1; k <= 20; ++k) {
    test::run_until(sim, k * 1e-4);
    probe.sample(sim);
  }
  const double R = 0.5e-3, sigma = 0.072;
  // Surface energy: σ 2πR per unit depth (2D) or σ 4πR² (3D).
  const double surface_energy = D == 2 ? sigma * 2 * std::numbers::pi * R : sigma * 4 * std::numbers::pi * R * R;
  double max_kinetic = 0.0;
  for (const auto& row : probe.rows()) max_kinetic = std::max(max_kinetic, row.kinetic);
  MESSAGE(D << "D: max kinetic / surface energy " << max_kinetic / surface_energy
            << ", final max speed " << probe.rows().back().max_speed
            << " m/s, aspect ratio " << probe.rows().back().aspect_ratio);
  // Spurious currents: measured at 0.3% (2D) of the surface energy; a drop that is not at rest
  // (a breathing or shape oscillation excited by a wrong initial state) carries several per cent.
  CHECK(max_kinetic < 0.01 * surface_energy);
  // Total momentum is zero and conserved to round-off, so the centre of mass cannot move.
  CHECK((probe.rows().back().centre - probe.rows().front().centre).norm() < 1e-9 * R);
  // Round: the gyration tensor's axes within 5% (a mode-2 deformation of 5% would show as ~1.1).
  CHECK(probe.rows().back().aspect_ratio < 1.05);
}
