#pragma once
// A scene: the particles and model a run starts from, and the probes that measure it. Scenes are
// compositions of the scene objects (fluid, numerics, drop, wall, adhesion); each named scene in
// scenes/ is a few lines that put them together.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "parameters.hpp"

namespace sph::scenarios {

// A measurement taken between steps. It may steer the run (the wall-viscosity switch) or end it
// early (the drop has left the wall), and writes its results at the end.
template <int D>
class Probe {
 public:
  virtual ~Probe() = default;
  virtual void sample(engine::Simulation<D>& sim) = 0;
  virtual bool finished(const engine::Simulation<D>&) const { return false; }
  virtual void report(const std::filesystem::path& out, nlohmann::json& summary) const = 0;
  // What it has measured so far, for checkpoints.
  virtual void save(engine::io::BinaryWriter& out) const = 0;
  virtual void load(engine::io::BinaryReader& in) = 0;
};

template <int D>
struct SceneSetup {
  engine::Particles<D> particles;
  engine::Model model;
  std::vector<std::unique_ptr<Probe<D>>> probes;
  double t_end = 0.0;          // s
  std::size_t steps = 0;       // > 0: run exactly this many steps instead
  double sample_every = 0.0;   // s between probe samples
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
