#pragma once
// Scene object: the liquid. ρ0, ν, the Tait γ, surface tension σ (or the cohesion k directly) and
// the numerical sound speed c0.
//
// c0 "auto" (MODEL.md fact 6): the larger of 10 × the largest expected speed (so the Mach number
// stays ≤ 0.1 and density varies by ≲ 1%) and √(100 P/ρ0), with P the largest pressure the liquid
// must hold: the cohesion's background tension k ρ0² (the attraction compresses the liquid until
// the Tait pressure balances it), plus the Laplace and hydrostatic pressures the scene names.
// Then P/(ρ0 c0²) ≤ 1%: the liquid is compressed by at most about 1%.
#include "engine/model.hpp"
#include "numerics.hpp"
#include "parameters.hpp"

namespace sph::scenarios {

struct FlowScale {
  double speed;     // m/s, the largest speed the scene expects
  double pressure;  // Pa, beyond the cohesion's: Laplace 2σ/R (3D) or σ/R (2D), ρ g H, ...
};

struct Fluid {
  double rho0, nu, gamma;
  double sigma;  // N/m: as asked, or as implied by a k given directly
  double k;      // m⁵/(kg s²); 0 = no cohesion
  double c0;     // m/s
};

void declare_fluid(ParamSet& params, double sigma_default);
// Resolves k and c0 (recording what "auto" became in `params`).
Fluid resolve_fluid(ParamSet& params, int dim, const Resolution& res, const FlowScale& flow);
void apply_fluid(const Fluid& fluid, engine::Model& model);

}  // namespace sph::scenarios
