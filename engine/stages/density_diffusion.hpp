#pragma once
// δ-SPH density diffusion between fluid particles (Molteni & Colagrossi 2009),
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
// after leaving the bulk) and acoustic noise; the wall takes no part.
//
// D_i is summed over the fluid pairs of the momentum equation, in the fluid-force stage's loop
// (stages/fluid_forces.hpp), as DualSPHysics sums it in its force interaction: the two share the
// pair's frame, j's fields and the kernel gradient, so the diffusion costs no pass of its own.
// This header holds its pair term. `apply_density_diffusion` adds factor × D_i to a fluid particle's
// target (the density, with factor Δt, after a kick-drift-kick step's last density reader; the
// density rate, with factor 1, under Verlet).
#include <span>

#include "engine/batch_vec.hpp"
#include "engine/pair_loop.hpp"

namespace sph::engine {

struct DensityDiffusion {
  double delta;    // δ
  double h, c0;    // m, m/s
  double rho0;     // kg/m³
  double gravity;  // m/s², along −e_{D−1}
  double eta2;     // m²
  double scale() const { return 2.0 * delta * h * c0; }  // m²/s
  double hydrostatic() const { return rho0 * gravity / (c0 * c0); }  // kg/m⁴
};

// Where the fluid-force stage writes D_i: nowhere (δ-SPH off) when `rate` is empty; ψ_ij in
// Fourtakas's form unless `renormalised`, in Antuono's with the renormalised gradients (which the
// stage reads from its clusters' rows) otherwise.
template <int D>
struct DiffusionPart {
  DensityDiffusion model{};
  bool renormalised = false;
  std::span<double> rate;
};

enum class DiffusionTerm { Off, Fourtakas, Antuono };  // which ψ_ij the stage sums, if any

// Calls f(std::integral_constant<DiffusionTerm, …>) with the form `part` asks for.
template <int D, class F>
decltype(auto) with_diffusion_form(const DiffusionPart<D>& part, F&& f) {
  using C = DiffusionTerm;
  if (part.rate.empty()) return f(std::integral_constant<C, C::Off>{});
  if (!part.renormalised) return f(std::integral_constant<C, C::Fourtakas>{});
  return f(std::integral_constant<C, C::Antuono>{});
}

// One batch's term of D_i / (2 δ h c0) per unit partner volume, −ψ_ij F r²/(r² + η²)
// (F = dW/dr / r), with ψ_ij of the diffused densities (ρ, or ρ − ρ̄ with a memory) and, in
// Antuono's form, the sum of the two renormalised gradients ⟨∇ρ⟩_i + ⟨∇ρ⟩_j (ignored in
// Fourtakas's). Odd in the pair (ψ_ji = −ψ_ij): i takes V_j times it, j takes −V_i times it.
template <DiffusionTerm Form, int D>
inline Batch diffusion_pair_term(const DensityDiffusion& model, const Batch& diffused_j, double diffused_i,
                                 const BatchVec<D>& gradient_sum, const BatchVec<D>& xij, const Batch& F,
                                 const Batch& r2) {
  static_assert(Form != DiffusionTerm::Off);
  Batch psi = diffused_j - diffused_i;
  if constexpr (Form == DiffusionTerm::Antuono) psi += 0.5 * gradient_sum.dot(xij);  // − ½ (⟨∇ρ⟩_i + ⟨∇ρ⟩_j) · x_ji
  else psi -= model.hydrostatic() * xij[D - 1];
  // 1/(r² + η²) as soon as r² is known, off the end of the chain (as in morris_viscosity_term).
  return -(psi * F * r2 * (1.0 / (r2 + model.eta2)));
}

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target);

// ρ̄ ← ρ̄ + (1 − e^{−Δt/τ}) (ρ − ρ̄): the running mean of ρ over τ that δ-SPH with a memory leaves
// alone (Model::diffusion_memory), after the step's last density write.
void update_density_mean(IndexRange range, double dt, double memory_time, std::span<const double> density,
                         std::span<double> density_mean);

}  // namespace sph::engine
