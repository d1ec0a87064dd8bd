// The step's graph as the stages declare it (engine/simulation.cpp, engine/task_graph.hpp): for
// every combination of stages a scene can ask for, no two stages that may run at the same time
// touch a field that one of them writes, every declared field exists, and each stage's body
// changes no field beyond those it declares it writes (checked by running the step one stage at
// a time and comparing every field's bytes before and after).
#include <doctest/doctest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>

#include "support/scenes.hpp"

using namespace sph;

namespace {
std::size_t digest(const std::vector<std::span<const std::byte>>& parts) {
  std::size_t h = 1469598103934665603ull;  // FNV-1a over the bytes
  for (const auto& part : parts)
    for (std::byte b : part) h = (h ^ static_cast<std::size_t>(b)) * 1099511628211ull;
  return h;
}

template <int D>
void check_declarations(const std::string& scene, const test::Overrides& overrides) {
  CAPTURE(scene);
  auto setup = test::build_scene<D>(scene, overrides);
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  const auto& graph = sim.graph();
  for (const auto& [a, b, field] : graph.conflicts()) FAIL_CHECK(a << " and " << b << " may run together on " << field);
  const auto fields = sim.declared_fields();
  for (std::size_t id = 0; id < graph.size(); ++id) {
    const auto& access = graph.access(id);
    for (const auto* names : {&access.reads, &access.writes})
      for (const auto& f : *names) {
        CAPTURE(f);
        CHECK(fields.count(f) == 1);
      }
  }
  for (int s = 0; s < 3; ++s) sim.step();  // past the first step's rebuild and cache fill
  std::map<std::string, std::size_t> before;
  sim.graph().run_in_order([&](std::size_t id, bool after) {
    std::map<std::string, std::size_t> now;
    for (const auto& [name, parts] : sim.declared_fields()) now[name] = digest(parts);
    if (!after) {
      before = std::move(now);
      return;
    }
    const auto& writes = graph.access(id).writes;
    for (const auto& [name, value] : now)
      if (value != before[name] && std::find(writes.begin(), writes.end(), name) == writes.end())
        FAIL_CHECK("stage " << graph.times()[id].name << " changed " << name << " without declaring it");
  });
}
}  // namespace

TEST_CASE("step graph: declarations hold for the impact (kick-drift-kick, wall, cohesion, ν')") {
  check_declarations<2>("impact", {{"dx", "0.16e-3"}});
  check_declarations<3>("impact", {{"dx", "0.2e-3"}});
}

TEST_CASE("step graph: declarations hold with every optional stage of kick-drift-kick switched on") {
  check_declarations<2>("impact", {{"dx", "0.16e-3"}, {"delta_sph", "0.1"}, {"shifting", "6"},
                                   {"wall_boundary", "extrapolated"}, {"wall_friction", "tangential"},
                                   {"artificial_stress", "0.2"}, {"tait_tension", "tension-kernel"},
                                   {"adhesion", "0.5"}});
  check_declarations<2>("laplace", {{"dx", "0.1e-3"}});  // damping without a wall
}

TEST_CASE("step graph: declarations hold for Verlet with density diffusion, and for the dam break") {
  check_declarations<2>("impact", {{"dx", "0.16e-3"}, {"integrator", "verlet"}, {"delta_sph", "0.1"},
                                   {"cohesion_form", "general"}});
  check_declarations<2>("dam-break", {{"dx", "0.05"}});
}
