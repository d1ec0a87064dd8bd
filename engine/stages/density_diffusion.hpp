#pragma once
// Stage: δ-SPH density diffusion between fluid particles (Molteni & Colagrossi 2009), with the
// hydrostatic part of the density difference taken out (Fourtakas et al. 2019, as DualSPHysics
// ships it), so that a resting liquid under gravity is not diffused towards uniform density:
//   D_i = 2 δ h c0 Σ_j (m_j/ρ_j) (ρ_j − ρ_i − ρ0 g (z_i − z_j)/c0²) (x_ji · ∇_i W_ij) / (r² + η²)
// (x_ji · ∇_i W_ij = −F r² ≥ 0). The hydrostatic difference is the linear Tait one,
// ρ^H_j − ρ^H_i = ρ0 g (z_i − z_j)/c0², exact to O(ρ0 g d/(γ B)) ≈ 1e-4 for a drop. It erodes the
// density memory a particle carries (the kernel-mass deficit it keeps after leaving the bulk) and
// acoustic noise; the wall takes no part. `apply_density_diffusion` adds factor × D_i to a
// fluid particle's target (the density, with factor Δt, after a kick-drift-kick step's last
// density reader; the density rate, with factor 1, under Verlet).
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
                       std::span<const double> density, std::span<double> diffusion_rate);

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target);

}  // namespace sph::engine
