#pragma once
// Stage: the Tait equation of state (eq. 4), p = B ((ρ/ρ0)^γ − 1), B = c0² ρ0 / γ.
#include <span>

#include "engine/particles.hpp"

namespace sph::engine {

struct Tait {
  double rho0, b, gamma;
  bool integer_gamma;  // γ = 7 (the default) by multiplication: exact and ~10× faster than pow
  Tait(double rho0_, double c0, double gamma_);
  double pressure(double rho) const;
  // Internal energy per unit mass, e(ρ) = ∫_{ρ0}^{ρ} p/ρ'² dρ', so that de/dρ = p/ρ² and e(ρ0) = 0.
  double internal_energy(double rho) const;
  // The same for the compressive part alone, ∫ max(p, 0)/ρ'² dρ': the energy whose gradient is
  // the force when tension is clipped (zero below ρ0).
  double compression_energy(double rho) const { return rho > rho0 ? internal_energy(rho) : 0.0; }
};

// Also writes p/ρ², the factor the momentum equation (eq. 2) takes per particle, so the pair
// loops do not divide. With `split_tension` the pressure kernel gets p⁺/ρ² = max(p, 0)/ρ² only;
// a non-empty `tension_over_density2` receives min(p, 0)/ρ² (for the tension kernel or the
// artificial stress). `pressure` always holds the Tait pressure itself.
void equation_of_state(IndexRange range, const Tait& eos, bool split_tension, std::span<const double> density,
                       std::span<double> pressure, std::span<double> pressure_over_density2,
                       std::span<double> tension_over_density2);

}  // namespace sph::engine
