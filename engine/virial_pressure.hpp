#pragma once
// The mechanical pressure of the liquid: each fluid particle's share of the virial,
//   P_i = (1 / (D V_i)) (m_i |v_i|² + ½ Σ_j x_ij · F_ij),   V_i = m_i / ρ_i,
// the kinetic part plus the pair forces between fluid particles: pressure (eq. 6, first term)
// and cohesion (second term). The viscous pairs are left out (at rest they carry μ|∇v|, under
// a pascal, and average out) and so are wall pairs: this is the bulk liquid's pressure.
// In the continuum limit, at rest, it is p − k ρ̃²; but the discrete kernel sums Σ_j V_j r dW/dr
// are not exactly −D, and against the bulk pressure p ≈ k ρ0² of 1.4–3.1 kPa an error of 1.5–3.5%
// is the 36–51 Pa by which p − k ρ̃² and the virial differ in the laplace runs: a Laplace jump.
// The virial is the momentum a plane through the bulk actually transmits, so it is what Laplace's
// law is about.
#include <span>

#include "simulation.hpp"

namespace sph::engine {

// Fills `out` (one entry per particle, Pa; wall particles get 0) from the state and the p/ρ² of
// the last force pass. Each entry is a fixed-order sum, so it does not depend on the thread count.
template <int D>
void virial_pressure(const Simulation<D>& sim, std::span<double> out);

}  // namespace sph::engine
