#pragma once
// `sphdrop calibrate tension --sigma S`: the cohesion k that gives surface tension S, measured by
// the oscillation period of a free drop against Rayleigh's, for the dimension, kernel, h/dx and
// h̃/h in use. Starts from the continuum k (MODEL.md fact 3) and iterates
// k ← k · S / σ_effective(k) until the period is within 0.5% of Rayleigh's (σ ∝ k to first
// order, so one or two corrections suffice). With `write`, stores k/k_continuum in
// scenarios/tension_calibration.csv, which every scene given σ uses after a rebuild.
#include "study_runner.hpp"

namespace sph::studies {

int calibrate_tension(const StudyOptions& options, double sigma, bool write_table);

}  // namespace sph::studies
