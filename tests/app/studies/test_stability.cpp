// The stability study's verdict on one run (app/studies/stability.cpp), from synthetic summaries.
// An impact can only lose energy: one that ends with more than its kinetic energy at the start
// gained is unstable however tidy its particles look (Verlet with δ-SPH at cfl 0.2 did: +3.0,
// no pair, φ_max 2.58 where kick-drift-kick gives 1.69; docs/stability.md).
#include <doctest/doctest.h>

#include "app/studies/stability.hpp"

using sph::app::studies::stability_outcome;

namespace {
nlohmann::json impact(double final_dissipated, double clumped = 0.0, double density_error = 0.01) {
  return {{"final_state", {{"clumped_fraction", clumped}, {"max_density_error", density_error}}},
          {"impact", {{"energy_J", {{"initial_kinetic", 1.0}, {"final_dissipated", final_dissipated}}}}}};
}
}  // namespace

TEST_CASE("stability outcome: energy gained, pairs, density error, failures") {
  CHECK(stability_outcome(impact(0.45)) == "stable");  // lost 45% of its kinetic energy
  CHECK(stability_outcome(impact(-0.5)) == "stable");  // gained half: inside the criterion
  CHECK(stability_outcome(impact(-3.0)) == "unstable: energy grew by more than the largest kinetic energy");
  CHECK(stability_outcome(impact(0.45, 0.02)).starts_with("unstable: particles clumped"));
  CHECK(stability_outcome(impact(0.45, 0.0, 0.2)) == "unstable: density error above 10%");
  nlohmann::json drop{{"final_state", {{"clumped_fraction", 0.0}, {"max_density_error", 0.01}}},
                      {"energy", {{"drift_over_max_kinetic", 1.5}}}};
  CHECK(stability_outcome(drop) == "unstable: energy grew by more than the largest kinetic energy");
  drop["failure"] = "the time step collapsed";
  CHECK(stability_outcome(drop) == "unstable: the time step collapsed");
}
