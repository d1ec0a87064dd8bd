#include "numerics.hpp"

#include <spdlog/fmt/fmt.h>

namespace sph::scenarios {

void declare_numerics(ParamSet& p, const NumericsDefaults& d) {
  p.define("dx", fmt::format("{:g}", d.dx));
  p.define("h_over_dx", fmt::format("{:g}", default_h_over_dx));
  p.define("kernel", "quintic-mod");
  p.define("tension_h_factor", "1.8");
  p.define("cohesion_form", "cancelled");
  p.define("tension_diagnostics", "false");
  p.define("tait_tension", "pressure-kernel");
  p.define("delta_sph", fmt::format("{:g}", d.remedies.delta_sph));
  p.define("delta_sph_form", "antuono");
  p.define("delta_sph_memory", fmt::format("{:g}", d.remedies.delta_sph_memory));
  p.define("artificial_stress", "0");
  p.define("shifting", fmt::format("{:g}", d.remedies.shifting));
  p.define("shifting_gate", fmt::format("{:g}", d.remedies.shifting_gate));
  p.define("cfl", "0.2");
  p.define("integrator", "kdk");
  p.define("dt", "0");
  p.define("dt_floor", "1e-3");
  p.define("skin", "0.3");
  p.define("search", "cell-list");
  p.define("escape", "stop");
  p.define("t_end", fmt::format("{:g}", d.t_end));
  p.define("steps", "0");
  p.define("sample_every", fmt::format("{:g}", d.sample_every));
  p.define("frame_every", "0");
  p.define("fault_nan_step", "0");
}

Resolution resolution(const ParamSet& p) {
  Resolution r;
  r.dx = p.real("dx");
  r.h_over_dx = p.real("h_over_dx");
  r.tension_h_factor = p.real("tension_h_factor");
  r.h = r.h_over_dx * r.dx;
  r.tension_h = r.tension_h_factor * r.h;
  r.kernel = *kernels::parse_kernel(p.choice("kernel"));
  return r;
}

void apply_numerics(const ParamSet& p, const Resolution& res, engine::Model& m) {
  using namespace engine;
  m.dx = res.dx;
  m.h = res.h;
  m.pressure_kernel = res.kernel;
  m.tension_h = res.tension_h;
  m.cohesion_form = p.choice("cohesion_form") == "general" ? CohesionForm::General : CohesionForm::Cancelled;
  m.tension_diagnostics = p.flag("tension_diagnostics");
  const std::string tension = p.choice("tait_tension");
  m.tait_tension = tension == "clip"             ? TaitTension::Clipped
                   : tension == "tension-kernel" ? TaitTension::TensionKernel
                   : tension == "difference"     ? TaitTension::Difference
                                                 : TaitTension::PressureKernel;
  m.density_diffusion = p.real("delta_sph");
  m.diffusion_form = p.choice("delta_sph_form") == "fourtakas" ? DiffusionForm::Fourtakas : DiffusionForm::Antuono;
  m.diffusion_memory = p.real("delta_sph_memory");
  m.artificial_stress = p.real("artificial_stress");
  m.shifting = p.real("shifting");
  m.shifting_gate = p.real("shifting_gate");
  m.cfl = p.real("cfl");
  m.integrator = p.choice("integrator") == "verlet" ? Integrator::Verlet : Integrator::KickDriftKick;
  // Fourtakas' form subtracts a hydrostatic density, which the running mean already holds.
  if (m.density_diffusion > 0.0 && m.diffusion_memory > 0.0 && m.diffusion_form != DiffusionForm::Antuono)
    throw BadInput(fmt::format("parameter delta_sph_memory = {:g} needs delta_sph_form = antuono "
                               "(set delta_sph_memory = 0 with fourtakas)", m.diffusion_memory));
  m.fixed_dt = p.real("dt");
  m.dt_floor = p.real("dt_floor") * m.cfl * m.h / m.c0;
  m.skin = p.real("skin") * res.dx;
  m.search = p.choice("search") == "kd-tree" ? SearchKind::KdTree : SearchKind::CellList;
  m.escape = p.choice("escape") == "remove" ? EscapePolicy::Remove : EscapePolicy::Stop;
}

}  // namespace sph::scenarios
