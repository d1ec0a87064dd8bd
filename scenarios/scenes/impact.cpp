// Scene `impact`: a drop hits a superhydrophobic wall, spreads, recoils and bounces off. Its
// defaults are the paper's Section 2.1 case: d0 = 2.18 mm, v0 = 0.54 m/s, ν = 1e-6 m²/s,
// σ = 0.072 N/m (water's, through the calibrated k), ρ0 = 1000 kg/m³, ν' = 1e-2 m²/s while it
// spreads and 7e-4 m²/s while it recoils, gravity on.
#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <numbers>

#include "scenarios/drop_setup.hpp"
#include "scenarios/probes/impact_probe.hpp"
#include "scenarios/updaters/wall_viscosity_switch.hpp"
#include "scenarios/wall.hpp"
#include "scenarios/wall_calibration.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class Impact final : public SceneBase<Impact> {
 public:
  SceneInfo info() const override {
    return {"impact", {2, 3}, "a drop hitting a superhydrophobic wall: spreading, recoil, rebound (paper Sec. 2.1)"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("impact");
    declare_numerics(p, {dim == 2 ? 0.04e-3 : 0.1e-3, 16e-3, 0.05e-3, drop_remedies});
    declare_fluid(p, 0.072);
    declare_drop(p, 2.18e-3, 0.2e-3);
    p.define("v0", "0.54");
    p.define("angle", "0");
    declare_wall(p);
    p.set("nu_wall", "auto");  // calibrated where available (scenarios/wall_calibration.hpp)
    p.define("nu_wall_recoil", "7e-4");
    p.set("escape", "remove");  // splash droplets that leave the domain are removed and counted
    p.set("frame_every", "1e-3");
    p.define("run_until", "t_end");
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    const double v0 = p.real("v0"), angle = p.real("angle") * std::numbers::pi / 180.0;
    DropScene s = resolve_drop_scene(p, D, v0 + 0.5);
    const double dx = s.res.dx, d0 = 2.0 * s.radius;
    const int layers = wall_layers(p, s.model.narrow_support(), dx);
    // The wall covers what the drop can reach: a pancake of φ ≈ 0.6 We^{1/4} + margin, and the
    // drift of an oblique impact over the contact time.
    const double we = s.fluid.rho0 * v0 * v0 * d0 / std::max(s.fluid.sigma, 1e-6);
    const double drift = v0 * std::sin(angle) * 20e-3;
    const double half_width = d0 * (0.55 * std::pow(std::max(we, 1.0), 0.25) + 0.35) + drift;
    const Wall<D> wall{0.0, engine::Vec<D>::Zero(), half_width, layers};

    // The drop starts 2 dx above the contact zone (probes/impact_probe.hpp), moving at v0.
    const double contact_height = s.res.h + 0.5 * dx;
    engine::Vec<D> centre = engine::Vec<D>::Zero(), velocity = engine::Vec<D>::Zero();
    centre[D - 1] = wall.surface + s.radius + contact_height + 2.0 * dx;
    velocity[0] = v0 * std::sin(angle);
    velocity[D - 1] = -v0 * std::cos(angle);
    if (D == 2 || angle > 0) centre[0] = -0.5 * drift;

    const std::optional<WallCalibration> calibrated =
        wall_calibration({D, s.res.kernel, s.res.h_over_dx, dx, d0, v0});
    if (p.is_auto("nu_wall")) p.resolve("nu_wall", calibrated ? calibrated->nu_wall : paper_nu_wall);

    SceneSetup<D> setup;
    add_drop_particles<D>(setup, s, centre, uniform_velocity<D>(velocity));
    add_wall<D>(setup.particles, wall, dx, s.fluid.rho0);
    setup.model = s.model;
    apply_wall(p, setup.model);
    engine::Vec<D> lo = engine::Vec<D>::Constant(-(half_width + d0)), hi = engine::Vec<D>::Constant(half_width + d0);
    lo[D - 1] = wall.surface - (layers + 1) * dx;
    hi[D - 1] = wall.surface + 5.0 * d0;
    set_domain<D>(setup.model, lo, hi);

    const double surface = D == 2 ? s.fluid.sigma * std::numbers::pi * d0 : s.fluid.sigma * std::numbers::pi * d0 * d0;
    using Until = typename ImpactProbe<D>::Config::Until;
    const std::string until = p.choice("run_until");
    const ContactGeometry<D> contact{d0, dx, wall.surface, contact_height, centre};
    typename ImpactProbe<D>::Config config{contact, p.real("nu_wall"), p.real("nu_wall_recoil"), v0, surface,
                                           until == "phi_max" ? Until::PhiMax : until == "liftoff" ? Until::Liftoff : Until::End};
    auto probe = std::make_unique<ImpactProbe<D>>(config);
    if (calibrated) probe->set_wall_calibration(*calibrated);
    setup.analyzers.push_back(std::move(probe));
    setup.updaters.push_back(std::make_unique<WallViscositySwitch<D>>(contact, p.real("nu_wall_recoil")));
    apply_run_control(p, setup);
    return setup;
  }
};
}  // namespace

std::unique_ptr<Scene> make_impact() { return std::make_unique<Impact>(); }

}  // namespace sph::scenarios
