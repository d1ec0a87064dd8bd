#include "tension.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>

#include "calibrations.hpp"

namespace sph::scenarios {

double continuum_coefficient(int dim) { return dim == 2 ? 5.0 / (7.0 * std::numbers::pi) : 31.0 / 140.0; }

double continuum_k(int dim, double sigma, double rho0, double tension_h) {
  return sigma / (continuum_coefficient(dim) * rho0 * rho0 * tension_h);
}

double continuum_sigma(int dim, double k, double rho0, double tension_h) {
  return continuum_coefficient(dim) * k * rho0 * rho0 * tension_h;
}

std::optional<double> calibration_ratio(const CalibrationKey& key) {
  // dim,kernel,h_over_dx,tension_h_factor,k_ratio,sigma_target,dx,radius,period_ms,rayleigh_period_ms,date
  for (const auto& c : calibration_rows("tension_calibration.csv", {"dim", "kernel", "h_over_dx", "tension_h_factor", "k_ratio"})) {
    const auto kernel = kernels::parse_kernel(c[1]);
    if (kernel && std::stoi(c[0]) == key.dim && *kernel == key.kernel && std::abs(std::stod(c[2]) - key.h_over_dx) < 1e-9 &&
        std::abs(std::stod(c[3]) - key.tension_h_factor) < 1e-9)
      return std::stod(c[4]);
  }
  return std::nullopt;
}

double k_for_sigma(const CalibrationKey& key, double sigma, double rho0, double tension_h) {
  const auto ratio = calibration_ratio(key);
  if (!ratio)
    spdlog::warn("no tension calibration for {}D, kernel {}, h/dx {}, h~/h {}: using the continuum k "
                 "(run `sphdrop calibrate tension`)", key.dim, kernels::to_string(key.kernel),
                 key.h_over_dx, key.tension_h_factor);
  return ratio.value_or(1.0) * continuum_k(key.dim, sigma, rho0, tension_h);
}

double sigma_for_k(const CalibrationKey& key, double k, double rho0, double tension_h) {
  return continuum_sigma(key.dim, k, rho0, tension_h) / calibration_ratio(key).value_or(1.0);
}

}  // namespace sph::scenarios
