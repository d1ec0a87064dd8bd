// Relaxation as the runner's operation (scenarios/relax.cpp): building a scene leaves its drop as
// laid out, moving with its initial velocity field; relax_drops moves the particles and gives
// them that field anew at their relaxed positions (the oscillation's mode 2).
#include <doctest/doctest.h>

#include "support/scenes.hpp"

using namespace sph;

TEST_CASE("the oscillation's drop: built as laid out with mode 2, relaxed, then mode 2 at the relaxed positions") {
  auto built = test::build_scene<2>("oscillation");
  REQUIRE(built.relaxations.size() == 1);
  const auto& drop = built.relaxations.front();
  REQUIRE(drop.duration > 0.0);
  REQUIRE(drop.count == built.particles.size());
  const auto laid_out = built.particles.position;
  for (std::size_t i = 0; i < drop.count; ++i) CHECK(built.particles.velocity[i] == drop.velocity(laid_out[i]));

  scenarios::relax_drops<2>(built.particles, built.relaxations);
  double moved = 0.0;
  for (std::size_t i = 0; i < drop.count; ++i) {
    moved = std::max(moved, (built.particles.position[i] - laid_out[i]).norm());
    CHECK(built.particles.velocity[i] == drop.velocity(built.particles.position[i]));
    CHECK(built.particles.velocity_previous[i] == built.particles.velocity[i]);
  }
  // The particles settled: some moved by more than round-off (a hundredth of a spacing).
  CHECK(moved > 0.01 * built.model.dx);
}
