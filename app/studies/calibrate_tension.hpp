#pragma once
// `sphdrop calibrate tension --sigma S`: the cohesion k that gives surface tension S, measured by
// the oscillation period of a free drop against Rayleigh's, for the dimension, kernel, h/dx and
// h̃/h in use. Starts from the continuum k (MODEL.md fact 3) and iterates
// k ← k · S / σ_effective(k) until the period is within 0.5% of Rayleigh's (σ ∝ k to first
// order, so one or two corrections suffice). With `write`, stores k/k_continuum in the user's
// tension_calibration.csv (scenarios/calibrations.hpp), which the next run given σ reads.
#include "study.hpp"

namespace sph::app::studies {

// One unit, the calibration. arguments: "sigma" (N/m), "write" (store the result).
const Study& tension_calibration();

}  // namespace sph::app::studies
