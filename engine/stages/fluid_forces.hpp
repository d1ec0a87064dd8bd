#pragma once
// Stage: fluid–fluid momentum exchange, pressure (eq. 2) and Morris viscosity with ν (eq. 3) or,
// where α > 0, Monaghan's artificial viscosity instead, on the pressure kernel, and optionally
// Monaghan's artificial stress. Writes the acceleration of fluid particles (wall particles get
// zero) and, from the same pairs, each fluid particle's nearest fluid partner within the kernel's
// support (m, +∞ where none), which the shift's pair gate reads (stages/particle_shift.hpp);
// where δ-SPH is on, each fluid particle's density diffusion rate D_i over the same pairs
// (stages/density_diffusion.hpp); where `density_rate` is given (Verlet), eq. 1's sum over the
// fluid pairs, m_j F v_ij · x_ij (wall particles get zero), as DualSPHysics sums it in its force
// interaction: the continuity stage adds the pairs with a wall particle (stages/continuity.hpp).
// x, m, ρ and p/ρ² come packed (engine/pair_loop.hpp, PairState), v and ⟨∇ρ⟩ too (PairMotion).
#include <span>

#include "density_diffusion.hpp"
#include "engine/neighbour_list.hpp"

namespace sph::engine {

struct ViscosityModel {
  double nu;          // m²/s (Morris)
  double eta2;        // m², η² = 0.01 h²
  double alpha = 0;   // artificial viscosity α; > 0 replaces the Morris term
  double c0 = 0, h = 0;
};

// Monaghan's (2000) artificial stress: to p_i/ρ_i² + p_j/ρ_j² it adds (R_i + R_j) f_ij⁴, with
// R = ε |p|/ρ² where p < 0 (0 elsewhere) and f_ij = W(r_ij)/W(Δp), Δp = dx: a short-range
// repulsion that holds particles apart where the liquid is in tension.
struct ArtificialStress {
  double epsilon = 0;        // ε, 0 = none
  double reference_W = 1;    // W(Δp)
};

// Sun et al.'s (2018) tensile instability control: where p_i < 0 and i is inside the liquid, the
// pressure force is −Σ_j m_j (p_j − p_i)/(ρ_i ρ_j) ∇_i W_ij instead of eq. 2's sum form, so a
// uniform tension pulls no pair together. Inside: the fluid's kernel concentration
// C_i = Σ_j V_j W_ij (self included) ≥ `interior`, or i has wall partners (the wall fills its
// kernel); elsewhere (a free surface) the sum form stays, which carries the surface's balance.
struct TensileControl {
  bool enabled = false;
  double interior = 0.95;
};

template <int D, class Kernel>
void fluid_forces(IndexRange range, const NeighbourList& list, const Kernel& W,
                  const ViscosityModel& viscosity, const ArtificialStress& stress, const TensileControl& control,
                  std::span<const Kind> kind, std::span<const PairState> state, std::span<const PairMotion<D>> motion,
                  std::span<const double> pressure, std::span<const double> tension_over_density2,
                  const DiffusionPart<D>& diffusion, std::span<Vec<D>> acceleration,
                  std::span<double> nearest_fluid_partner, std::span<double> density_rate = {});

}  // namespace sph::engine
