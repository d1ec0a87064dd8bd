// Scene `still-drop`: a drop at rest, no gravity, no wall. It must stay at rest and round.
#include "scenarios/drop_setup.hpp"
#include "scenarios/probes/drop_probe.hpp"
#include "scenarios/probes/energy_probe.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class StillDrop final : public SceneBase<StillDrop> {
 public:
  SceneInfo info() const override {
    return {"still-drop", {2, 3}, "a drop at rest, no gravity, no wall: it must stay at rest and round"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("still-drop");
    declare_numerics(p, {dim == 2 ? 0.05e-3 : 0.1e-3, 2e-3, 0.05e-3, drop_remedies});
    declare_fluid(p, 0.072);
    declare_drop(p, 1e-3, 0.1e-3);
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    DropScene s = resolve_drop_scene(p, D, 0.0);
    SceneSetup<D> setup;
    add_drop_particles<D>(setup, s, engine::Vec<D>::Zero(), uniform_velocity<D>(engine::Vec<D>::Zero()));
    setup.model = s.model;
    set_domain<D>(setup.model, engine::Vec<D>::Constant(-4 * s.radius), engine::Vec<D>::Constant(4 * s.radius));
    setup.analyzers.push_back(std::make_unique<DropProbe<D>>());
    setup.analyzers.push_back(std::make_unique<EnergyProbe<D>>());
    apply_run_control(p, setup);
    return setup;
  }
};
}  // namespace

std::unique_ptr<Scene> make_still_drop() { return std::make_unique<StillDrop>(); }

}  // namespace sph::scenarios
