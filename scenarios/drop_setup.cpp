#include "drop_setup.hpp"

#include <spdlog/fmt/fmt.h>

namespace sph::scenarios {

void declare_drop(ParamSet& p, double d0_default, double relax_default) {
  p.define("d0", fmt::format("{:g}", d0_default));
  p.define("layout", "shells");
  p.define("relax_time", fmt::format("{:g}", relax_default));
}

DropScene resolve_drop_scene(ParamSet& p, int dim, double speed, double extra_pressure) {
  DropScene s;
  s.res = resolution(p);
  s.radius = 0.5 * p.real("d0");
  if (s.res.dx > 0.2 * s.radius)
    throw BadInput(fmt::format("parameter dx = {:g} m is too coarse for the drop: it must be at most "
                               "d0/10 = {:g} m", s.res.dx, 0.2 * s.radius));
  if (s.radius / s.res.dx > 400)
    throw BadInput(fmt::format("parameter dx = {:g} m is too fine for the drop: d0/dx must be at most 800", s.res.dx));
  const double sigma = p.real("sigma");
  const double laplace = (dim == 3 ? 2.0 : 1.0) * sigma / s.radius;
  s.fluid = resolve_fluid(p, dim, s.res, {speed, laplace + extra_pressure});
  apply_fluid(s.fluid, s.model);
  apply_numerics(p, s.res, s.model);
  s.layout = p.choice("layout") == "lattice" ? Layout::Lattice : Layout::Shells;
  s.relax_time = p.real("relax_time");
  return s;
}

template <int D>
void add_drop_particles(SceneSetup<D>& setup, const DropScene& s, const engine::Vec<D>& centre,
                        const VelocityField<D>& velocity) {
  DropRelaxation<D> relaxation{setup.particles.size(), 0, s.model, s.relax_time, velocity};
  for (int d = 0; d < D; ++d)
    relaxation.model.domain_lo[d] = centre[d] - 4 * s.radius, relaxation.model.domain_hi[d] = centre[d] + 4 * s.radius;
  relaxation.count =
      add_drop<D>(setup.particles, {s.radius, centre, engine::Vec<D>::Zero(), s.layout}, s.res.dx, s.fluid.rho0);
  for (std::size_t i = relaxation.first; i < setup.particles.size(); ++i)
    setup.particles.velocity[i] = setup.particles.velocity_previous[i] = velocity(setup.particles.position[i]);
  setup.relaxations.push_back(std::move(relaxation));
}

template void add_drop_particles<2>(SceneSetup<2>&, const DropScene&, const engine::Vec<2>&, const VelocityField<2>&);
template void add_drop_particles<3>(SceneSetup<3>&, const DropScene&, const engine::Vec<3>&, const VelocityField<3>&);

}  // namespace sph::scenarios
