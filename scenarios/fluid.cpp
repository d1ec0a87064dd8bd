#include "fluid.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "tension.hpp"

namespace sph::scenarios {

void declare_fluid(ParamSet& p, double sigma_default) {
  p.define("rho0", "1000");
  p.define("nu", "1e-6");
  p.define("gamma", "7");
  p.define("sigma", fmt::format("{:g}", sigma_default));
  p.define("k", "auto");
  p.define("c0", "auto");
}

Fluid resolve_fluid(ParamSet& p, int dim, const Resolution& res, const FlowScale& flow) {
  Fluid f;
  f.rho0 = p.real("rho0");
  f.nu = p.real("nu");
  f.gamma = p.real("gamma");
  const CalibrationKey key{dim, res.kernel, res.h_over_dx, res.tension_h_factor};
  if (p.is_auto("k")) {
    f.sigma = p.real("sigma");
    f.k = f.sigma > 0 ? k_for_sigma(key, f.sigma, f.rho0, res.tension_h) : 0.0;
    p.resolve("k", f.k);
  } else {
    f.k = p.real("k");
    f.sigma = sigma_for_k(key, f.k, f.rho0, res.tension_h);
  }
  if (p.is_auto("c0")) {
    const double pressure = f.k * f.rho0 * f.rho0 + flow.pressure;
    f.c0 = std::max(10.0 * flow.speed, std::sqrt(100.0 * pressure / f.rho0));
    f.c0 = std::max(f.c0, 1.0);  // a floor for scenes at rest with no tension
    p.resolve("c0", f.c0);
  } else {
    f.c0 = p.real("c0");
    if (f.c0 < 3.0 * flow.speed)
      throw BadInput(fmt::format("parameter c0 = {:g} m/s is too small for this flow: it must be at "
                                 "least 3 × the expected speed {:g} m/s (10 × is advised)", f.c0, flow.speed));
  }
  return f;
}

void apply_fluid(const Fluid& f, engine::Model& m) {
  m.rho0 = f.rho0;
  m.nu = f.nu;
  m.gamma = f.gamma;
  m.c0 = f.c0;
  m.cohesion = f.k > 0;
  m.cohesion_k = f.k;
  m.sigma_for_time_step = f.sigma;
}

}  // namespace sph::scenarios
