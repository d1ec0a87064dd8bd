// Scene drop-on-wall (scenarios/scenes/drop_on_wall.cpp): no fluid crosses the wall, and the drop
// settles.
#include <doctest/doctest.h>

#include "scenarios/probes/drop_probe.hpp"
#include "support/scenes.hpp"

using namespace sph;

TEST_CASE_TEMPLATE("drop-on-wall: no fluid particle crosses the wall and the drop settles", V, engine::Vec<2>,
                   engine::Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  auto setup = test::relaxed_scene<D>("drop-on-wall");
  const double dx = setup.model.dx;
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  scenarios::DropProbe<D> probe(-0.5 * dx);  // the wall's top layer is half a spacing below z = 0
  for (int k = 0; k <= 40; ++k) {
    test::run_until(sim, k * 0.5e-3);
    probe.sample(sim);
  }
  // Largest vertical centre speed in the first and in the last 5 ms of 20 ms.
  double early = 0.0, late = 0.0, lowest = 1.0;
  std::size_t crossed = 0;
  for (const auto& row : probe.rows()) {
    const double speed = std::abs(row.centre_velocity[D - 1]);
    if (row.t <= 5e-3) early = std::max(early, speed);
    if (row.t >= 15e-3) late = std::max(late, speed);
    lowest = std::min(lowest, row.lowest);
    crossed = std::max(crossed, row.below_wall);
  }
  MESSAGE(D << "D: lowest fluid particle " << lowest / dx << " dx above the surface; largest vertical centre speed "
            << early << " m/s in the first 5 ms, " << late << " m/s in the last 5 ms");
  CHECK(crossed == 0);
  CHECK(lowest > 0.0);  // fluid stays above the wall surface (it rides ~1.3-1.5 dx above it)
  // The drop sinks a little onto the wall and bounces on it with a period of ~8-10 ms, damped by
  // ν and the wall viscosity: measured, the bounce's speed falls to 0.17 (2D) and 0.24 (3D) of
  // its early value within 20 ms; an undamped or growing bounce (a wall that feeds energy in)
  // would stay near 1.
  CHECK(early > 0.0);
  CHECK(late < 0.5 * early);
}
