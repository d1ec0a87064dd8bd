// Scene `lattice`: the kernel claim. A block of fluid on a jittered square/cubic lattice, held
// in a closed box of wall particles, no viscosity, no gravity, no cohesion, under uniform
// compression (strain < 0: density ρ0 (1 + strain)^−D, positive pressure) or tension
// (strain > 0). Bell-shaped kernels, whose second derivative is negative near the origin, pair
// particles up under compression (Swegle's criterion); the paper's modified quintic should not.
#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <random>

#include "scenarios/fluid.hpp"
#include "scenarios/numerics.hpp"
#include "scenarios/probes/energy_probe.hpp"
#include "scenarios/probes/lattice_probe.hpp"
#include "scenarios/wall.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class Lattice final : public SceneBase<Lattice> {
 public:
  SceneInfo info() const override {
    return {"lattice", {2, 3}, "a jittered lattice under compression or tension: does the kernel pair particles?"};
  }
  ParamSet parameters(int dim) const override {
    ParamSet p("lattice");
    declare_numerics(p, {0.1e-3, 2e-3, 0.05e-3});
    declare_fluid(p, 0.0);
    p.set("nu", "0");
    p.set("c0", "20");
    p.define("d0", dim == 2 ? "6e-3" : "2.4e-3");  // the side of the block
    p.define("jitter", "0.1");
    p.define("strain", "-0.01");
    p.define("seed", "1");
    p.define("wall_layers", "auto");
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    const Resolution res = resolution(p);
    const double side = p.real("d0"), dx = res.dx;
    const int n = static_cast<int>(std::lround(side / dx));
    if (n < 16) throw BadInput(fmt::format("parameter d0 = {:g} m: the block must be at least 16 dx wide", side));
    if (std::pow(n, D) > 2e6) throw BadInput("parameters d0/dx: the block would exceed 2 million particles");
    const Fluid fluid = resolve_fluid(p, D, res, {1.0, 0.0});
    SceneSetup<D> setup;
    apply_fluid(fluid, setup.model);
    apply_numerics(p, res, setup.model);
    const double density = fluid.rho0 * std::pow(1.0 + p.real("strain"), -D);
    std::mt19937_64 rng(static_cast<std::uint64_t>(p.integer("seed")));
    std::uniform_real_distribution<double> jitter(-p.real("jitter") * dx, p.real("jitter") * dx);
    const double mass = density * std::pow(dx, D);  // each particle stands for dx^D at the strained density
    std::array<int, D> k{};
    auto visit = [&](auto&& self, int d) -> void {
      if (d == D) {
        engine::Vec<D> x;
        for (int c = 0; c < D; ++c) x[c] = (k[c] + 0.5) * dx - 0.5 * side + jitter(rng);
        setup.particles.add(engine::Kind::Fluid, mass, x, engine::Vec<D>::Zero(), density);
        return;
      }
      for (k[d] = 0; k[d] < n; ++k[d]) self(self, d + 1);
    };
    visit(visit, 0);
    add_box<D>(setup.particles, side, wall_layers(p, setup.model.narrow_support(), dx), dx, fluid.rho0);
    setup.model.wall = true;
    setup.model.wall_viscosity = 0.0;
    set_domain<D>(setup.model, engine::Vec<D>::Constant(-side), engine::Vec<D>::Constant(side));
    const double margin = 3.0 * res.h;
    setup.analyzers.push_back(std::make_unique<LatticeProbe<D>>(engine::Vec<D>::Zero(), 0.5 * side - margin, dx));
    setup.analyzers.push_back(std::make_unique<EnergyProbe<D>>());
    apply_run_control(p, setup);
    return setup;
  }

 private:
  // A closed box of wall particles around [−side/2, side/2]^D, `layers` deep.
  template <int D>
  static void add_box(engine::Particles<D>& p, double side, int layers, double dx, double rho0) {
    const int n = static_cast<int>(std::lround(side / dx));
    std::array<int, D> k{};
    auto visit = [&](auto&& self, int d) -> void {
      if (d == D) {
        bool inside = true;
        for (int c = 0; c < D; ++c) inside = inside && k[c] >= 0 && k[c] < n;
        if (inside) return;
        engine::Vec<D> x;
        for (int c = 0; c < D; ++c) x[c] = (k[c] + 0.5) * dx - 0.5 * side;
        p.add(engine::Kind::Wall, rho0 * std::pow(dx, D), x, engine::Vec<D>::Zero(), rho0);
        return;
      }
      for (k[d] = -layers; k[d] < n + layers; ++k[d]) self(self, d + 1);
    };
    visit(visit, 0);
  }
};
}  // namespace

std::unique_ptr<Scene> make_lattice() { return std::make_unique<Lattice>(); }

}  // namespace sph::scenarios
