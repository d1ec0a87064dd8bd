#pragma once
// Test helpers: a named scene built with parameter overrides, without the CLI (building runs no
// simulation; relaxed_scene relaxes its drops as the runner does).
#include <string>
#include <utility>
#include <vector>

#include "scenarios/scene.hpp"

namespace sph::test {

using Overrides = std::vector<std::pair<std::string, std::string>>;

template <int D>
scenarios::SceneSetup<D> build_scene(const std::string& name, const Overrides& overrides = {}) {
  const scenarios::Scene* scene = scenarios::find_scene(name);
  if (!scene) throw std::runtime_error("no scene " + name);
  scenarios::ParamSet params = scene->parameters(D);
  for (const auto& [k, v] : overrides) params.set(k, v);
  if constexpr (D == 2) return scene->build2(params);
  else return scene->build3(params);
}

// The scene as a run starts it: built, then its drops relaxed (what the runner does first).
template <int D>
scenarios::SceneSetup<D> relaxed_scene(const std::string& name, const Overrides& overrides = {}) {
  auto setup = build_scene<D>(name, overrides);
  scenarios::relax_drops<D>(setup.particles, setup.relaxations);
  return setup;
}

template <int D>
void run_until(engine::Simulation<D>& sim, double t_end) {
  while (sim.time() < t_end) sim.step();
}

}  // namespace sph::test
