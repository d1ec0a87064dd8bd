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
engine::Particles<D> drop_particles(const DropScene& s, const engine::Vec<D>& centre,
                                    const engine::Vec<D>& velocity) {
  engine::Particles<D> drop;
  add_drop<D>(drop, {s.radius, centre, engine::Vec<D>::Zero(), s.layout}, s.res.dx, s.fluid.rho0);
  engine::Model relax_model = s.model;
  for (int d = 0; d < D; ++d)
    relax_model.domain_lo[d] = centre[d] - 4 * s.radius, relax_model.domain_hi[d] = centre[d] + 4 * s.radius;
  engine::Particles<D> relaxed = relax_drop<D>(drop, relax_model, s.relax_time);
  for (std::size_t i = 0; i < relaxed.size(); ++i) relaxed.velocity[i] = relaxed.velocity_previous[i] = velocity;
  return relaxed;
}

template engine::Particles<2> drop_particles<2>(const DropScene&, const engine::Vec<2>&, const engine::Vec<2>&);
template engine::Particles<3> drop_particles<3>(const DropScene&, const engine::Vec<3>&, const engine::Vec<3>&);

}  // namespace sph::scenarios
