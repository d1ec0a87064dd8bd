#pragma once
// The wall-viscosity commands: `calibrate wall-viscosity --target-phi X` (the ν' that gives
// φ_max = X) and `study wall-viscosity` (the paper's Fig. 4: ν' ∈ {1e-2, 1e-4, 1e-6} m²/s and a
// verdict on each of its three claims).
#include "study.hpp"

namespace sph::app::studies {

// With `write`, also runs the paper's ν' = 1e-2 m²/s and stores both in
// the user's wall_viscosity_calibration.csv (scenarios/calibrations.hpp), which the next run's
// `nu_wall=auto` reads.
// One unit, the calibration. arguments: "target_phi", "write".
const Study& wall_viscosity_calibration();
// One unit a wall viscosity.
const Study& wall_viscosity_study();

}  // namespace sph::app::studies
