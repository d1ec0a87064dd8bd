#pragma once
// How users' σ becomes the cohesion coefficient k (MODEL.md fact 3). The continuum relation for a
// flat interface, σ = C_D k ρ0² h̃ with C_2 = 5/(7π) and C_3 = 31/140, is the starting guess; the
// discrete model's σ differs, and `sphdrop calibrate tension` measures the ratio
// k_calibrated / k_continuum that restores it, per dimension, kernel, h/dx and h̃/h. The table is
// tension_calibration.csv, read at run time (calibrations.hpp: the user's rows before the shipped
// data/calibrations/ ones).
#include <optional>

#include "kernels/kernel_kind.hpp"

namespace sph::scenarios {

double continuum_coefficient(int dim);  // C_D
double continuum_k(int dim, double sigma, double rho0, double tension_h);
double continuum_sigma(int dim, double k, double rho0, double tension_h);

struct CalibrationKey {
  int dim;
  kernels::KernelKind kernel;
  double h_over_dx;
  double tension_h_factor;
};

// k_calibrated / k_continuum from the table, if this configuration has been calibrated.
std::optional<double> calibration_ratio(const CalibrationKey& key);

// The cohesion k that gives surface tension σ: the calibrated ratio times the continuum k (the
// continuum k alone, with a warning, where no calibration exists).
double k_for_sigma(const CalibrationKey& key, double sigma, double rho0, double tension_h);
// The σ a given k produces, by the same calibration.
double sigma_for_k(const CalibrationKey& key, double k, double rho0, double tension_h);

}  // namespace sph::scenarios
