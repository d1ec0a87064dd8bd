#pragma once
// A scene: the particles and model a run starts from, the relaxation its drops need before it,
// and the operations that act during it (scenarios/run/operations.hpp: the updaters that change
// the model, the analyzers, here called probes, that measure it). Scenes are compositions of the
// scene objects (fluid, numerics, drop, wall, adhesion); each named scene in scenes/ is a few
// lines that put them together. Building one runs no simulation: the runner relaxes its drops
// (scenarios/relax.hpp) before the run loop.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "parameters.hpp"
#include "relax.hpp"
#include "run/operations.hpp"

namespace sph::scenarios {

template <int D>
struct SceneSetup {
  engine::Particles<D> particles;
  engine::Model model;
  std::vector<DropRelaxation<D>> relaxations;              // run before the run loop
  std::vector<std::unique_ptr<Updater<D>>> updaters;       // act after every step
  std::vector<std::unique_ptr<Analyzer<D>>> analyzers;     // sample every sample_every
  double t_end = 0.0;          // s
  std::size_t steps = 0;       // > 0: run exactly this many steps instead
  double sample_every = 0.0;   // s between the analyzers' samples
  double frame_every = 0.0;    // s between VTK frames, 0 = none
  std::size_t nan_step = 0;    // guard test hook
};

struct SceneInfo {
  std::string name;
  std::vector<int> dims;
  std::string description;
};

class Scene {
 public:
  virtual ~Scene() = default;
  virtual SceneInfo info() const = 0;
  int default_dim() const { return info().dims.back(); }
  // The keys this scene reads, with their defaults for `dim`.
  virtual ParamSet parameters(int dim) const = 0;
  virtual SceneSetup<2> build2(ParamSet& params) const = 0;
  virtual SceneSetup<3> build3(ParamSet& params) const = 0;
};

// Implements build2 / build3 from the derived scene's `template <int D> build(ParamSet&)`.
template <class Derived>
class SceneBase : public Scene {
 public:
  SceneSetup<2> build2(ParamSet& p) const override { return derived().template build<2>(p); }
  SceneSetup<3> build3(ParamSet& p) const override { return derived().template build<3>(p); }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

const std::vector<std::unique_ptr<Scene>>& scene_registry();
const Scene* find_scene(std::string_view name);

}  // namespace sph::scenarios
