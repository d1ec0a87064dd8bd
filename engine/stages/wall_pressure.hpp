#pragma once
// Stage: the wall's pressure extrapolated from the fluid (Adami, Hu & Adams 2012, eq. 27, the
// wall at rest), in place of the dynamic boundary condition's own continuity density:
//   p_w = (Σ_f p_f W_wf + g · Σ_f ρ_f (x_w − x_f) W_wf) / Σ_f W_wf,   ρ_w = ρ0 (p_w/B + 1)^{1/γ},
// g the gravity vector (−g e_{D−1}): the hydrostatic part the fluid would have at the wall
// particle. A wall pushes and never pulls, so p_w ≥ 0 (ρ_w ≥ ρ0, the dynamic wall's floor too); a
// wall particle without fluid neighbours rests at p_w = 0. The dynamic wall's density only rises
// as fluid compresses it, which holds the fluid 0.82 h above the wall; the extrapolated pressure
// meets the fluid's own, so the fluid rests at about half a spacing from the wall surface.
// Writes pressure, density and p/ρ² of wall particles only.
#include <span>

#include "engine/neighbour_list.hpp"
#include "equation_of_state.hpp"

namespace sph::engine {

template <int D, class Kernel>
void wall_pressure(IndexRange range, const NeighbourList& list, const Kernel& W, const Tait& eos, double gravity,
                   std::span<const Kind> kind, std::span<const Vec<D>> position, std::span<double> density,
                   std::span<double> pressure, std::span<double> pressure_over_density2);

}  // namespace sph::engine
