// Scene `drop-on-wall`: a drop resting under gravity on a superhydrophobic wall. No fluid may
// cross the wall, and the drop settles.
#include "scenarios/drop_setup.hpp"
#include "scenarios/probes/drop_probe.hpp"
#include "scenarios/probes/energy_probe.hpp"
#include "scenarios/wall.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class DropOnWall final : public SceneBase<DropOnWall> {
 public:
  SceneInfo info() const override {
    return {"drop-on-wall", {2, 3}, "a drop resting under gravity on a superhydrophobic wall"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("drop-on-wall");
    declare_numerics(p, {dim == 2 ? 0.05e-3 : 0.1e-3, 5e-3, 0.05e-3, drop_remedies});
    declare_fluid(p, 0.072);
    declare_drop(p, 1e-3, 0.1e-3);
    declare_wall(p);
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    DropScene s = resolve_drop_scene(p, D, std::sqrt(2.0 * p.real("gravity") * 1e-3) + 0.1);
    const double dx = s.res.dx;
    const Wall<D> wall{0.0, engine::Vec<D>::Zero(), 2.0 * s.radius, wall_layers(p, s.model.narrow_support(), dx)};
    engine::Vec<D> centre = engine::Vec<D>::Zero();
    centre[D - 1] = wall.surface + s.radius + dx;  // a spacing above the surface: it settles onto it
    SceneSetup<D> setup;
    add_drop_particles<D>(setup, s, centre, uniform_velocity<D>(engine::Vec<D>::Zero()));
    add_wall<D>(setup.particles, wall, dx, s.fluid.rho0);
    setup.model = s.model;
    apply_wall(p, setup.model);
    engine::Vec<D> lo = engine::Vec<D>::Constant(-4 * s.radius), hi = engine::Vec<D>::Constant(4 * s.radius);
    lo[D - 1] = wall.surface - (wall.layers + 2) * dx;
    hi[D - 1] = wall.surface + 6 * s.radius;
    set_domain<D>(setup.model, lo, hi);
    setup.analyzers.push_back(std::make_unique<DropProbe<D>>(top_layer(wall, dx)));
    setup.analyzers.push_back(std::make_unique<EnergyProbe<D>>());
    apply_run_control(p, setup);
    return setup;
  }
};
}  // namespace

std::unique_ptr<Scene> make_drop_on_wall() { return std::make_unique<DropOnWall>(); }

}  // namespace sph::scenarios
