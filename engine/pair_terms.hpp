#pragma once
// Pair evaluators: one pair's coefficient from (r², F = dW/dr / r, particle properties), no
// loop inside. The stages multiply them by x_ij or v_ij and sum over neighbours. They evaluate a
// batch of 8 pairs at once (kernels/simd.hpp): i's properties are one double, j's and the pair's
// a batch.
#include "kernels/simd.hpp"

namespace sph::engine {

// Momentum, pressure part (eq. 2 / eq. 6 first term): the coefficient of x_ij in
// −m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij, with ∇_i W_ij = F x_ij.
inline auto pressure_term(const auto& mass_j, const auto& p_over_rho2_i, const auto& p_over_rho2_j,
                          const auto& F) {
  return -mass_j * (p_over_rho2_i + p_over_rho2_j) * F;
}

// Morris et al. (1997) laminar viscosity (eq. 3): the coefficient of v_ij in
// m_j 4ν (x_ij · ∇_i W_ij) / ((ρ_i + ρ_j)(r² + η²)), with x_ij · ∇_i W_ij = F r².
// F < 0, so the coefficient is ≤ 0: it damps the relative velocity. The division is of the
// denominator alone, which is known as soon as r² is: it runs beside the square root and the
// kernel instead of after them, at the end of the pair's chain.
inline auto morris_viscosity_term(const auto& mass_j, double nu, const auto& F, const auto& r2,
                                  const auto& rho_i, const auto& rho_j, double eta2) {
  return 4.0 * mass_j * nu * F * r2 * (1.0 / ((rho_i + rho_j) * (r2 + eta2)));
}

// Monaghan (1992) artificial viscosity, the option peer codes use for the dam break: the
// coefficient of x_ij in −m_j Π_ij ∇_i W_ij, with Π_ij = −α c0 h (v_ij·x_ij) / (ρ̄_ij (r² + η²))
// for approaching pairs (v_ij·x_ij < 0) and 0 otherwise; ρ̄_ij = (ρ_i + ρ_j)/2.
inline auto artificial_viscosity_term(const auto& mass_j, double alpha, double c0, double h, const auto& vx,
                                      const auto& r2, const auto& rho_i, const auto& rho_j, double eta2,
                                      const auto& F) {
  const auto pi_ij = -alpha * c0 * h * vx / (0.5 * (rho_i + rho_j) * (r2 + eta2));
  return kernels::select(vx < 0.0, -mass_j * pi_ij * F, 0.0 * F);
}

// Van der Waals cohesion (eq. 6 second term) with p̃/ρ̃² = −k (MODEL.md fact 1): the coefficient
// of x_ij in 2k m_j ∇_i W̃_ij. F̃ < 0, so it pulls i towards j.
inline auto cohesion_term(const auto& mass_j, double k, const auto& F_tension) {
  return 2.0 * k * mass_j * F_tension;
}

}  // namespace sph::engine
