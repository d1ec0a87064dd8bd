// Scene `laplace`: drops of four radii at rest, far apart, in one run; the pressure jump inside
// each against σ/R (2D) or 2σ/R (3D) gives the effective σ.
#include <spdlog/fmt/fmt.h>

#include "scenarios/drop_setup.hpp"
#include "scenarios/probes/laplace_probe.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class Laplace final : public SceneBase<Laplace> {
 public:
  SceneInfo info() const override {
    return {"laplace", {2, 3}, "drops of four radii at rest: the pressure jump against the Laplace law"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("laplace");
    declare_numerics(p, {dim == 2 ? 0.04e-3 : 0.1e-3, 6e-3, 0.05e-3, drop_remedies});
    declare_fluid(p, 0.072);
    declare_drop(p, 5e-3, 0.2e-3);  // d0: the largest drop (R from 1.1 to 2.5 mm: R ≫ h̃)
    p.set("tension_diagnostics", "true");
    // Damped to static equilibrium by default: undamped, the drops' interior rings acoustically by
    // ±100 Pa, as much as the jumps (docs/surface-tension.md); 2500/s settles them within 3.5 ms.
    p.define("damping_rate", "2500");
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    if (!p.flag("tension_diagnostics"))
      throw BadInput("parameter tension_diagnostics = false: scene laplace needs rho~ (set it to true)");
    DropScene s = resolve_drop_scene(p, D, 0.0);
    const double largest = s.radius;
    SceneSetup<D> setup;
    std::vector<typename LaplaceProbe<D>::DropRange> drops;
    double x = 0.0;
    for (const double fraction : {0.44, 0.6, 0.8, 1.0}) {
      s.radius = fraction * largest;
      engine::Vec<D> centre = engine::Vec<D>::Zero();
      centre[0] = x + s.radius;
      const auto first = static_cast<std::uint32_t>(setup.particles.size());
      add_drop_particles<D>(setup, s, centre, uniform_velocity<D>(engine::Vec<D>::Zero()));
      drops.push_back({first, static_cast<std::uint32_t>(setup.particles.size()), centre, s.radius});
      x += 2 * s.radius + 4 * s.model.tension_h + 4 * s.res.dx;  // beyond the cohesion's reach
    }
    setup.model = s.model;
    setup.model.damping_rate = p.real("damping_rate");
    engine::Vec<D> lo = engine::Vec<D>::Constant(-2 * largest), hi = engine::Vec<D>::Constant(2 * largest);
    hi[0] = x + largest;
    set_domain<D>(setup.model, lo, hi);
    const double settle = 0.25 * p.real("t_end");
    setup.analyzers.push_back(std::make_unique<LaplaceProbe<D>>(drops, s.fluid.sigma, s.fluid.k,
                                                                s.fluid.rho0 * s.fluid.nu, s.model.tension_h, settle));
    apply_run_control(p, setup);
    return setup;
  }
};
}  // namespace

std::unique_ptr<Scene> make_laplace() { return std::make_unique<Laplace>(); }

}  // namespace sph::scenarios
