#pragma once
// Stage: the renormalised density gradient of δ-SPH's Antuono et al. (2010) form,
//   ⟨∇ρ⟩_i = L_i⁻¹ Σ_j V_j (ρ_j − ρ_i) ∇_i W_ij,   L_i = Σ_j V_j (x_j − x_i) ⊗ ∇_i W_ij,
// over fluid neighbours (Randles & Libersky 1996): exact for a linear field, also where the
// kernel is cut by a free surface or a wall, since L_i renormalises for the missing neighbours.
// With ∇_i W_ij = F x_ij (x_ij = x_i − x_j, F = W'/r < 0), L_i = −Σ_j V_j F x_ij x_ijᵀ is
// symmetric positive definite. A particle whose L_i is near singular (fewer than D independent
// neighbours: splash) gets a zero gradient, so its diffusion falls back to the plain form. x, V
// and the diffused density come packed, the leading fields of PairState (engine/pair_loop.hpp).
#include <span>

#include "engine/neighbour_list.hpp"
#include "engine/pair_loop.hpp"

namespace sph::engine {

template <int D, class Kernel>
void density_gradient(IndexRange range, const NeighbourList& list, const Kernel& W, std::span<const Kind> kind,
                      std::span<const PairState> state, std::span<Vec<D>> gradient);

}  // namespace sph::engine
