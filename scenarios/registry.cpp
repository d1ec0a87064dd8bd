#include "scenes/scenes.hpp"

namespace sph::scenarios {

const std::vector<std::unique_ptr<Scene>>& scene_registry() {
  static const std::vector<std::unique_ptr<Scene>> scenes = [] {
    std::vector<std::unique_ptr<Scene>> s;
    s.push_back(make_impact());
    s.push_back(make_still_drop());
    s.push_back(make_drop_on_wall());
    s.push_back(make_oscillation());
    s.push_back(make_laplace());
    s.push_back(make_square());
    s.push_back(make_lattice());
    s.push_back(make_dam_break());
    return s;
  }();
  return scenes;
}

const Scene* find_scene(std::string_view name) {
  for (const auto& s : scene_registry())
    if (s->info().name == name) return s.get();
  return nullptr;
}

}  // namespace sph::scenarios
