// Scene `oscillation`: a free drop (no gravity, no wall) given a mode-2 velocity field, whose
// period measures the surface tension against Rayleigh's formula.
#include <spdlog/fmt/fmt.h>

#include "scenarios/drop_setup.hpp"
#include "scenarios/probes/energy_probe.hpp"
#include "scenarios/probes/oscillation_probe.hpp"
#include "scenarios/rayleigh.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class Oscillation final : public SceneBase<Oscillation> {
 public:
  SceneInfo info() const override {
    return {"oscillation", {2, 3}, "a free drop set oscillating in mode 2: its period against Rayleigh's"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("oscillation");
    const double period = rayleigh_period(dim, 2, 0.072, 1000.0, 1.09e-3);
    declare_numerics(p, {dim == 2 ? 0.04e-3 : 0.1e-3, 3.0 * period, period / 60.0, drop_remedies});
    declare_fluid(p, 0.072);
    declare_drop(p, 2.18e-3, 0.2e-3);
    p.define("amplitude", "0.05");
    return p;
  }
  // The potential flow of mode 2 whose radial surface speed is ε ω R P_2 (3D) or ε ω R cos 2θ
  // (2D), ω Rayleigh's: a deformation of amplitude ≈ ε R a quarter period later.
  //   2D: φ = A (x² − y²)/2, v = A (x, −y), A = ε ω
  //   3D: φ = A (z² − (x² + y²)/2), v = A (−x, −y, 2z), A = ε ω / 2
  template <int D>
  static engine::Vec<D> mode2_velocity(const engine::Vec<D>& x, double A) {
    if constexpr (D == 2) return A * engine::Vec<2>(x[0], -x[1]);
    else return A * engine::Vec<3>(-x[0], -x[1], 2.0 * x[2]);
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    // Rayleigh's ω for the σ asked for (not the σ a given k implies through the calibration), so
    // that the initial velocity field, and with it the amplitude, does not depend on the
    // calibration table: the measured period moves by 1-5% between deformations of 8% and 10%.
    const double sigma = p.real("sigma");
    DropScene s = resolve_drop_scene(p, D, 0.0);
    const double omega = rayleigh_omega(D, 2, sigma > 0 ? sigma : s.fluid.sigma, s.fluid.rho0, s.radius);
    const double A = p.real("amplitude") * omega * (D == 2 ? 1.0 : 0.5);
    SceneSetup<D> setup;
    // Relaxation keeps the drop at rest; the mode-2 field is given to the relaxed particles.
    add_drop_particles<D>(setup, s, engine::Vec<D>::Zero(),
                          [A](const engine::Vec<D>& x) { return mode2_velocity<D>(x, A); });
    setup.model = s.model;
    set_domain<D>(setup.model, engine::Vec<D>::Constant(-4 * s.radius), engine::Vec<D>::Constant(4 * s.radius));
    setup.analyzers.push_back(std::make_unique<OscillationProbe<D>>(sigma > 0 ? sigma : s.fluid.sigma, s.fluid.rho0, s.radius));
    setup.analyzers.push_back(std::make_unique<EnergyProbe<D>>());
    apply_run_control(p, setup);
    return setup;
  }
};
}  // namespace

std::unique_ptr<Scene> make_oscillation() { return std::make_unique<Oscillation>(); }

}  // namespace sph::scenarios
