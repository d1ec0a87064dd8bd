// Scene dam-break (scenarios/scenes/dam_break.cpp): a short, coarse dam break pinned (front and
// checksum), and its graph holds only the stages it needs.
#include <doctest/doctest.h>

#include <algorithm>

#include "support/command.hpp"
#include "support/scenes.hpp"

TEST_CASE("dam-break regression: 2D, dx = 5 cm, 0.3 s") {
  const auto s = sph::test::run_summary("run dam-break --dim 2 --set dx=0.05 --set t_end=0.3", "dam");
  // At T = 1.33 (t = 0.3 s) the front has run to Z = 1.79 (x = 1.79 a); Martin & Moyce measured
  // Z ≈ 1.55 there: the coarse run is ahead, as the fine ones are (up to 20% at dx = 0.01 m; the
  // README, "The dam break", explains the experiment's clock delay). The checksum and the front
  // error (by 7e-13) moved when each row's fluid partners were re-ordered, j < i first
  // (engine/neighbour_list.hpp), and again (by 7e-13) when that split went and the partners
  // came in the search's order: the sums run in another order; and (by 2.3e-13) when |x_ij| and
  // 1/|x_ij| went from a Newton reciprocal square root to sqrt and a division (pair_loop.hpp);
  // and (by 2.0e-13) when the density rate's fluid pairs were summed in the fluid-force loop and
  // its wall pairs apart (stages/continuity.hpp): two partial sums added instead of one; and (by
  // −4.4e-14) when the fluid forces went once per pair on clusters, summed in fixed point
  // (stages/fluid_forces.hpp).
  CHECK(s["steps"].get<int>() == 1951);
  CHECK(s["checksum"].get<std::string>() == "e60a6c398d90c21e");
  CHECK(s["dam_break"]["max_relative_front_error_up_to_T3"].get<double>() == doctest::Approx(0.16704596796182103).epsilon(1e-9));
}

TEST_CASE("dam-break graph: no cohesion, no tension density, no adhesion") {
  auto setup = sph::test::build_scene<2>("dam-break", {{"dx", "0.05"}});
  const sph::engine::Simulation<2> sim(sph::engine::Particles<2>{}, setup.model);
  auto names = sim.graph().node_names();
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"accelerations", "cluster_fluid_state", "cluster_records", "continuity",
                                          "equation_of_state", "fluid_forces", "gravity",
                                          "neighbours", "pair_motion", "pair_state", "time_step", "verlet_update",
                                          "wall_forces"});
}
