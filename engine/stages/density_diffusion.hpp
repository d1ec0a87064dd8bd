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
// gathered x_j, m_j, ρ_j and the kernel gradient, so the diffusion costs no pass of its own. This
// header holds its pair term. `apply_density_diffusion` adds factor × D_i to a fluid particle's
// target (the density, with factor Δt, after a kick-drift-kick step's last density reader; the
// density rate, with factor 1, under Verlet).
#include <span>
#include <tuple>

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
// stage reads from its PairMotion records) otherwise.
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

// One batch's term of D_i / (2 δ h c0), −V_j ψ_ij F r²/(r² + η²), as a one-part tuple to append
// to the force stage's contributions (an empty one where δ-SPH is off). F = dW/dr / r. ψ_ij is
// taken of the diffused density (ρ, or ρ − ρ̄ with a memory: p.diffused_density_j and i's);
// Antuono's form reads the gradients ⟨∇ρ⟩_j and ⟨∇ρ⟩_i. V_j and j's fields come with the batch
// (PairState records).
template <DiffusionTerm Form, int D>
inline auto diffusion_term(const Pairs<D>& p, const DiffusionPart<D>& part, const Batch& F, double diffused_density_i,
                           const BatchVec<D>& gradient_j, const Vec<D>& gradient_i) {
  if constexpr (Form == DiffusionTerm::Off) {
    return std::tuple<>{};
  } else {
    Batch psi = p.diffused_density_j - diffused_density_i;
    if constexpr (Form == DiffusionTerm::Antuono) {  // − ½ (⟨∇ρ⟩_i + ⟨∇ρ⟩_j) · x_ji, with x_ji = −x_ij
      BatchVec<D> gradient_sum = gradient_j;
      gradient_sum += BatchVec<D>(gradient_i);
      psi += 0.5 * gradient_sum.dot(p.xij);
    } else {
      psi -= part.model.hydrostatic() * p.xij[D - 1];
    }
    // 1/(r² + η²) as soon as r² is known, off the end of the chain (as in morris_viscosity_term).
    return std::tuple{-(p.volume_j * psi * F * p.r2 * (1.0 / (p.r2 + part.model.eta2)))};
  }
}

// Stores D_i from the sum of diffusion_term, the last part of the stage's sums.
template <DiffusionTerm Form, int D, class Sums>
inline void store_diffusion(const DiffusionPart<D>& part, std::size_t i, const Sums& sums) {
  if constexpr (Form != DiffusionTerm::Off) part.rate[i] = part.model.scale() * std::get<std::tuple_size_v<Sums> - 1>(sums);
}

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target);

// ρ̄ ← ρ̄ + (1 − e^{−Δt/τ}) (ρ − ρ̄): the running mean of ρ over τ that δ-SPH with a memory leaves
// alone (Model::diffusion_memory), after the step's last density write.
void update_density_mean(IndexRange range, double dt, double memory_time, std::span<const double> density,
                         std::span<double> density_mean);

}  // namespace sph::engine
