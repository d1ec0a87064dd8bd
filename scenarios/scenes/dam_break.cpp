// Scene `dam-break`: the benchmark every SPH user knows, in the layout of DualSPHysics'
// CaseDambreakVal2D: a water column of width a = 1 m and height 2 m at the left end of a tank
// 4 m long and 3 m high, gravity 9.81 m/s², no cohesion, Tait γ = 7 with c0 = 20 √(g H),
// Verlet with the corrector every 40 steps, CFL 0.2, dx = 0.01 m, h = √2 dx. Morris viscosity
// with water's ν, or Monaghan's artificial viscosity (viscosity=artificial, α = 0.02).
#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "scenarios/fluid.hpp"
#include "scenarios/numerics.hpp"
#include "scenarios/probes/dam_break_probe.hpp"
#include "scenarios/wall.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class DamBreak final : public SceneBase<DamBreak> {
 public:
  SceneInfo info() const override {
    return {"dam-break", {2, 3}, "a water column collapsing in a tank (DualSPHysics' CaseDambreakVal2D layout)"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("dam-break");
    declare_numerics(p, {dim == 2 ? 0.01 : 0.05, 0.8, 0.01});
    p.set("h_over_dx", "1.41421356237");
    p.set("integrator", "verlet");
    p.set("escape", "remove");
    declare_fluid(p, 0.0);
    p.define("gravity", "9.81");
    p.define("viscosity", "laminar");
    p.define("alpha", "0.02");
    p.define("column_width", "1");
    p.define("column_height", "2");
    p.define("tank_length", "4");
    p.define("tank_height", "3");
    p.define("wall_layers", "auto");
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    const Resolution res = resolution(p);
    const double dx = res.dx, a = p.real("column_width"), H = p.real("column_height");
    const double L = p.real("tank_length"), tank = p.real("tank_height"), g = p.real("gravity");
    const double depth = D == 3 ? 0.5 * a : 0.0;  // 3D: a slab of the tank, walls on both sides
    if (a < 10 * dx || H < 10 * dx) throw BadInput("parameter dx: the column must be at least 10 dx wide and high");
    if (a > L || H > tank) throw BadInput("parameters column_width/column_height: the column must fit in the tank");
    if (std::pow(a / dx, D - 1) * (H / dx) * (D == 3 ? depth / dx : 1.0) > 5e6)
      throw BadInput("parameter dx: the column would exceed 5 million particles");
    // DualSPHysics' sound speed for this case: 20 √(g H).
    if (p.is_auto("c0")) p.resolve("c0", 20.0 * std::sqrt(g * H));
    const Fluid fluid = resolve_fluid(p, D, res, {std::sqrt(2.0 * g * H), fluid_pressure(p, g, H)});
    SceneSetup<D> setup;
    apply_fluid(fluid, setup.model);
    apply_numerics(p, res, setup.model);
    setup.model.gravity = g;
    setup.model.wall = true;
    setup.model.wall_viscosity = fluid.nu;
    if (p.choice("viscosity") == "artificial")
      setup.model.artificial_viscosity = setup.model.wall_artificial_viscosity = p.real("alpha");

    // The column, at hydrostatic density: ρ = ρ0 (1 + ρ0 g (H − z)/B)^{1/γ}.
    const double B = fluid.c0 * fluid.c0 * fluid.rho0 / fluid.gamma;
    const int nx = static_cast<int>(std::lround(a / dx)), nz = static_cast<int>(std::lround(H / dx));
    const int ny = D == 3 ? static_cast<int>(std::lround(depth / dx)) : 1;
    for (int k = 0; k < ny; ++k)
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nz; ++j) {
          engine::Vec<D> x;
          x[0] = (i + 0.5) * dx;
          if constexpr (D == 3) x[1] = (k + 0.5) * dx;
          x[D - 1] = (j + 0.5) * dx;
          const double rho = fluid.rho0 * std::pow(1.0 + fluid.rho0 * g * (H - x[D - 1]) / B, 1.0 / fluid.gamma);
          setup.particles.add(engine::Kind::Fluid, fluid.rho0 * std::pow(dx, D), x, engine::Vec<D>::Zero(), rho);
        }
    add_tank<D>(setup.particles, L, tank, depth, wall_layers(p, setup.model.narrow_support(), dx), dx, fluid.rho0);
    engine::Vec<D> lo = engine::Vec<D>::Constant(-0.5), hi = engine::Vec<D>::Constant(L + 0.5);
    hi[D - 1] = tank + H;
    if constexpr (D == 3) hi[1] = depth + 0.5;
    set_domain<D>(setup.model, lo, hi);
    setup.analyzers.push_back(std::make_unique<DamBreakProbe<D>>(a, g, dx, setup.model.narrow_support()));
    apply_run_control(p, setup);
    return setup;
  }

 private:
  static double fluid_pressure(const ParamSet& p, double g, double H) { return p.real("rho0") * g * H; }

  // Floor and side walls of the tank [0, L] × [0, tank] (× [0, depth] in 3D), `layers` deep.
  template <int D>
  static void add_tank(engine::Particles<D>& p, double L, double tank, double depth, int layers, double dx, double rho0) {
    const int nx = static_cast<int>(std::lround(L / dx)), nz = static_cast<int>(std::lround(tank / dx));
    const int ny = D == 3 ? static_cast<int>(std::lround(depth / dx)) : 1;
    const int y_lo = D == 3 ? -layers : 0, y_hi = D == 3 ? ny + layers : 1;
    for (int k = y_lo; k < y_hi; ++k)
      for (int i = -layers; i < nx + layers; ++i)
        for (int j = -layers; j < nz; ++j) {
          const bool inside = i >= 0 && i < nx && j >= 0 && (D == 2 || (k >= 0 && k < ny));
          if (inside) continue;
          engine::Vec<D> x;
          x[0] = (i + 0.5) * dx;
          if constexpr (D == 3) x[1] = (k + 0.5) * dx;
          x[D - 1] = (j + 0.5) * dx;
          p.add(engine::Kind::Wall, rho0 * std::pow(dx, D), x, engine::Vec<D>::Zero(), rho0);
        }
  }
};
}  // namespace

std::unique_ptr<Scene> make_dam_break() { return std::make_unique<DamBreak>(); }

}  // namespace sph::scenarios
