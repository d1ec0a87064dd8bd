#pragma once
// `sphdrop study stability`: numerical stability on stiff and extreme cases, coarse enough to run
// in minutes. Stiff: wall viscosity 1e-2 and 1e-1 m²/s with explicit and implicit drag, sound
// speeds up to 100 m/s, cohesion 10× the calibrated k, h/dx from 1.0 to 2.0. Extreme: impacts at
// We ≈ 300 and beyond, oblique, a drop resting 1 s, very coarse and very fine dx. Integrators:
// the energy drift of Verlet and kick-drift-kick at several CFL numbers on an undamped oscillating
// drop. One row a case: parameters, time-step policy, steps, limiting criterion, largest density
// error, energy drift, closest pair over dx, outcome. Writes stability.csv.
#include "study.hpp"

namespace sph::app::studies {

const Study& stability_study();  // one unit a case: case00, case01, ...

// A run's outcome from its summary.json: "stable", or "unstable: " and why (a failure, over 1%
// clumped, a density error above 10%, or energy gained beyond the largest kinetic energy).
std::string stability_outcome(const nlohmann::json& summary);

}  // namespace sph::app::studies
