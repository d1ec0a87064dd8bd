#pragma once
// The wall viscosity ν' that sphdrop's wall needs to match a measured φ_max. The paper tuned ν'
// for its own wall; sphdrop's dynamic-boundary wall, on which the fluid rides about h above the
// wall surface, transmits the same ν' far more weakly (only the kernel's tail overlaps), so it
// needs a larger one. `sphdrop calibrate wall-viscosity --target-phi X --write` measures it; the
// table is wall_viscosity_calibration.csv, read at run time (calibrations.hpp), keyed by dimension, kernel,
// h/dx, dx, d0 and v0. `nu_wall=auto` takes the calibrated value where the key matches, else the
// paper's 1e-2 m²/s.
#include <optional>

#include "kernels/kernel_kind.hpp"

namespace sph::scenarios {

struct WallCalibrationKey {
  int dim;
  kernels::KernelKind kernel;
  double h_over_dx, dx, d0, v0;
};

struct WallCalibration {
  double nu_wall;               // m²/s, calibrated
  double phi_max;               // what it gives
  double phi_max_with_paper_nu; // what the paper's ν' = 1e-2 m²/s gives on sphdrop's wall
  double target;
};

std::optional<WallCalibration> wall_calibration(const WallCalibrationKey& key);

inline constexpr double paper_nu_wall = 1e-2;  // m²/s, the paper's spreading value (Section 2.1)

}  // namespace sph::scenarios
