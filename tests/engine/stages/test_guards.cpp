// The guards (engine/stages/guards.cpp, engine/simulation.cpp): a NaN, an escaped particle and a
// collapsing time step each stop the run with exit code 3 and a message naming what happened.
#include <doctest/doctest.h>

#include <filesystem>
#include <limits>
#include <vector>

#include "engine/stages/guards.hpp"
#include "support/command.hpp"

using sph::test::sphdrop;

TEST_CASE("guard: a NaN names the stage, the step and the particle (exit 3)") {
  const auto out = sph::test::scratch_folder("nan");
  const auto r = sphdrop("run still-drop --dim 2 --quiet --set fault_nan_step=5 --out " + out.string());
  CHECK(r.exit_code == 3);
  // Particle 0's velocity is poisoned before step 5; the drift of that step moves it to NaN.
  CHECK(r.err.find("non-finite position after stage kdk_open at step 5") != std::string::npos);
  CHECK(r.err.find("particle 0 (fluid)") != std::string::npos);
  CHECK(std::filesystem::exists(out / "summary.json"));  // the outputs so far, with the failure
  std::filesystem::remove_all(out);
}

TEST_CASE("guard: a particle leaving the domain stops the run when the scene says stop (exit 3)") {
  const auto out = sph::test::scratch_folder("escape");
  // A 20 m/s impact splashes particles sideways out of the domain within a fraction of a ms.
  const auto r = sphdrop("run impact --dim 2 --quiet --set dx=0.16e-3 --set v0=20 "
                         "--set escape=stop --set frame_every=0 --out " + out.string());
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("a particle left the domain in stage kdk_open at step") != std::string::npos);
  CHECK(r.err.find("(fluid) at (") != std::string::npos);
  std::filesystem::remove_all(out);
}

TEST_CASE("guard: with escape=remove the same splash is followed, and the escaped particles counted") {
  const auto out = sph::test::scratch_folder("remove");
  const auto r = sphdrop("run impact --dim 2 --quiet --set dx=0.16e-3 --set v0=20 "
                         "--set escape=remove --set frame_every=0 --set t_end=2e-3 --out " + out.string());
  CHECK(r.exit_code == 0);
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  // Some fluid particles escaped, not all; they stay in the arrays as removed particles, so the
  // run's particle count is still the scene's.
  const auto removed = summary["removed_particles"].get<std::size_t>();
  const auto fluid = summary["fluid_particles"].get<std::size_t>();
  CHECK(removed > 0);
  CHECK(removed < fluid);
  CHECK(summary["particles"].get<std::size_t>() == fluid + summary["wall_particles"].get<std::size_t>());
  std::filesystem::remove_all(out);
}

TEST_CASE("guard: a time step below its floor stops the run and names the limiting criterion (exit 3)") {
  const auto out = sph::test::scratch_folder("dt");
  // A floor of 1 × the acoustic step at rest: as soon as anything moves, Δt falls below it.
  const auto r = sphdrop("run still-drop --dim 2 --quiet --set dt_floor=1 --out " + out.string());
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("the time step collapsed at step") != std::string::npos);
  CHECK(r.err.find("limited by the acoustic criterion") != std::string::npos);
  std::filesystem::remove_all(out);
}

TEST_CASE("guard: first_non_finite finds the lowest particle with ±inf or NaN, and only those") {
  using sph::engine::first_non_finite;
  using sph::engine::no_particle;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Finite extremes (the largest, the smallest subnormal, −0) are not flagged.
  std::vector<double> v(3 * 37, 1.0);
  v[5] = std::numeric_limits<double>::max(), v[6] = -std::numeric_limits<double>::denorm_min(), v[7] = -0.0;
  CHECK(first_non_finite({0, 37}, v, 3) == no_particle);
  CHECK(first_non_finite({0, 111}, v, 1) == no_particle);
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    auto w = v;
    w[3 * 20 + 2] = bad, w[3 * 31] = bad;  // particles 20 (its last coordinate) and 31
    CHECK(first_non_finite({0, 37}, w, 3) == 20);
    CHECK(first_non_finite({21, 37}, w, 3) == 31);  // a range's own lowest
    CHECK(first_non_finite({0, 20}, w, 3) == no_particle);
    CHECK(first_non_finite({0, 111}, w, 1) == 62);
  }
}
