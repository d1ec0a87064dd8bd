#include "equation_of_state.hpp"

#include <algorithm>
#include <cmath>

namespace sph::engine {

Tait::Tait(double rho0_, double c0, double gamma_)
    : rho0(rho0_), b(c0 * c0 * rho0_ / gamma_), gamma(gamma_),
      integer_gamma(gamma_ == std::round(gamma_) && gamma_ >= 1 && gamma_ <= 16) {}

double Tait::pressure(double rho) const {
  const double ratio = rho / rho0;
  if (integer_gamma) {
    double power = ratio;
    for (int k = 1; k < static_cast<int>(gamma); ++k) power *= ratio;
    return b * (power - 1.0);
  }
  return b * (std::pow(ratio, gamma) - 1.0);
}

double Tait::internal_energy(double rho) const {
  const double ratio = rho / rho0;
  return b / rho0 * ((std::pow(ratio, gamma - 1.0) - 1.0) / (gamma - 1.0) + (1.0 / ratio - 1.0));
}

void equation_of_state(IndexRange range, const Tait& eos, bool split_tension, std::span<const double> density,
                       std::span<double> pressure, std::span<double> pressure_over_density2,
                       std::span<double> tension_over_density2) {
  for (std::size_t i = range.begin; i < range.end; ++i) {
    const double p = eos.pressure(density[i]);
    const double rho2 = density[i] * density[i];
    pressure[i] = p;
    pressure_over_density2[i] = (split_tension ? std::max(p, 0.0) : p) / rho2;
    if (!tension_over_density2.empty()) tension_over_density2[i] = std::min(p, 0.0) / rho2;
  }
}

}  // namespace sph::engine
