#pragma once
// Stage: δ-SPH density diffusion between fluid particles (Molteni & Colagrossi 2009),
//   D_i = 2 δ h c0 Σ_j (m_j/ρ_j) ψ_ij (x_ji · ∇_i W_ij) / (r² + η²)   (x_ji · ∇_i W_ij = −F r² ≥ 0),
// with the smooth part of the density difference ρ_j − ρ_i taken out of ψ_ij, in one of two forms:
//  - Antuono et al. (2010): ψ_ij = ρ_j − ρ_i − ½ (⟨∇ρ⟩_i + ⟨∇ρ⟩_j) · x_ji, with the renormalised
//    gradients of stages/density_gradient.hpp. Any linear density field is left alone: the
//    hydrostatic one, and the one by which a drop's Tait pressure balances its cohesion near the
//    surface (ρ̃ falls there, and the Tait density with it).
//  - Fourtakas et al. (2019, as DualSPHysics ships it): ψ_ij = ρ_j − ρ_i − ρ0 g (z_i − z_j)/c0²,
//    the linear Tait hydrostatic difference, exact to O(ρ0 g d/(γ B)) ≈ 1e-4 for a drop. It
//    diffuses the cohesion's density gradient away, which raises a drop's surface pressure and
//    lowers its effective σ by 7% (docs/fast-impacts.md).
// The diffusion erodes the density memory a particle carries (the kernel-mass deficit it keeps
// after leaving the bulk) and acoustic noise; the wall takes no part. An empty `density_gradient`
// selects Fourtakas's form. `apply_density_diffusion` adds factor × D_i to a fluid particle's
// target (the density, with factor Δt, after a kick-drift-kick step's last density reader; the
// density rate, with factor 1, under Verlet).
#include <span>

#include "engine/neighbour_list.hpp"

namespace sph::engine {

struct DensityDiffusion {
  double delta;    // δ
  double h, c0;    // m, m/s
  double rho0;     // kg/m³
  double gravity;  // m/s², along −e_{D−1}
  double eta2;     // m²
};

template <int D, class Kernel>
void density_diffusion(IndexRange range, const NeighbourList& list, const Kernel& W,
                       const DensityDiffusion& diffusion, std::span<const Kind> kind,
                       std::span<const Vec<D>> position, std::span<const double> mass,
                       std::span<const double> density, std::span<const Vec<D>> density_gradient,
                       std::span<double> diffusion_rate);

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target);

}  // namespace sph::engine
