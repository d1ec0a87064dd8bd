// The wall-viscosity switch (scenarios/updaters/wall_viscosity_switch.cpp) is an updater checked
// every step: the output interval cannot move it, so the run's state does not depend on it.
#include <doctest/doctest.h>

#include <fstream>

#include "support/command.hpp"

using namespace sph::test;

namespace {
struct Outcome {
  nlohmann::json summary;
  std::size_t phi_rows;  // lines of phi.csv
};

Outcome impact(const std::string& sample_every) {
  const auto out = scratch_folder("switch-" + sample_every);
  const auto r = sphdrop("run impact --dim 2 --quiet --set dx=0.08e-3 --set t_end=8e-3 --set frame_every=0 "
                         "--set sample_every=" + sample_every + " --out " + out.string());
  REQUIRE(r.exit_code == 0);
  std::ifstream summary(out / "summary.json"), phi(out / "phi.csv");
  Outcome o{nlohmann::json::parse(summary), 0};
  for (std::string line; std::getline(phi, line);) ++o.phi_rows;
  std::filesystem::remove_all(out);
  return o;
}
}  // namespace

TEST_CASE("the coarse 2D impact ends in the same state whether its probes sample every 0.05 ms or every 0.13 ms") {
  const Outcome often = impact("0.05e-3"), seldom = impact("0.13e-3");
  // The two runs sampled differently, and the wall viscosity switched in both, at one step.
  CHECK(often.phi_rows > 2 * seldom.phi_rows);
  REQUIRE(often.summary["wall_viscosity_switch"]["step"].is_number());
  CHECK(often.summary["wall_viscosity_switch"]["step"] == seldom.summary["wall_viscosity_switch"]["step"]);
  CHECK(often.summary["steps"] == seldom.summary["steps"]);
  CHECK(often.summary["checksum"] == seldom.summary["checksum"]);
}
