// Scene `square` (2D): a square of fluid at rest relaxes, under surface tension alone, into a
// circle of the same area.
#include <spdlog/fmt/fmt.h>

#include "scenarios/drop_setup.hpp"
#include "scenarios/probes/energy_probe.hpp"
#include "scenarios/probes/shape_probe.hpp"
#include "scenes.hpp"

namespace sph::scenarios {

namespace {
class Square final : public SceneBase<Square> {
 public:
  SceneInfo info() const override {
    return {"square", {2}, "a square of fluid relaxing into a circle of equal area under surface tension"};
  }
  ParamSet parameters(int) const override {
    ParamSet p("square");
    declare_numerics(p, {0.04e-3, 30e-3, 0.5e-3, drop_remedies});
    declare_fluid(p, 0.072);
    p.define("d0", "2e-3");  // the side of the square
    return p;
  }
  template <int D>
  SceneSetup<D> build(ParamSet& p) const {
    if constexpr (D != 2) {
      throw BadInput("scene square is 2D only (--dim 2)");
    } else {
      const Resolution res = resolution(p);
      const double side = p.real("d0");
      if (res.dx > side / 10) throw BadInput(fmt::format("parameter dx = {:g} m: at most d0/10 for scene square", res.dx));
      const double sigma = p.real("sigma");
      const Fluid fluid = resolve_fluid(p, 2, res, {0.0, sigma / (0.5 * side)});
      SceneSetup<2> setup;
      apply_fluid(fluid, setup.model);
      apply_numerics(p, res, setup.model);
      const int n = static_cast<int>(std::lround(side / res.dx));
      const double spacing = side / n;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          setup.particles.add(engine::Kind::Fluid, fluid.rho0 * spacing * spacing,
                              {(i + 0.5) * spacing - 0.5 * side, (j + 0.5) * spacing - 0.5 * side},
                              engine::Vec<2>::Zero(), fluid.rho0);
      set_domain<2>(setup.model, engine::Vec<2>::Constant(-2 * side), engine::Vec<2>::Constant(2 * side));
      setup.analyzers.push_back(std::make_unique<ShapeProbe>(spacing, fluid.rho0));
      setup.analyzers.push_back(std::make_unique<EnergyProbe<2>>());
      apply_run_control(p, setup);
      return setup;
    }
  }
};
}  // namespace

std::unique_ptr<Scene> make_square() { return std::make_unique<Square>(); }

}  // namespace sph::scenarios
