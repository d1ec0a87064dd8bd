#pragma once
// Stage: the continuity equation (eq. 1), dρ_i/dt = Σ_j m_j v_ij · ∇_i W_ij, for fluid particles
// (fluid and wall neighbours) and wall particles (fluid neighbours: the dynamic boundary
// condition lets wall density, hence wall pressure, rise as fluid approaches), as Verlet
// integrates it. The fluid pairs' sum comes from the fluid-force stage's loop, which shares their
// x_j, v_j, m_j and kernel gradient (stages/fluid_forces.hpp) and leaves it in `density_rate`
// (zero for wall particles); this stage adds the pairs with a wall particle: a fluid particle's
// wall partners, a wall particle's fluid partners. x and m come from the PairState records the
// force loop reads, v from PairMotion records.
#include <span>

#include "engine/neighbour_list.hpp"
#include "engine/pair_loop.hpp"

namespace sph::engine {

template <int D, class Kernel>
void add_wall_continuity(IndexRange range, const NeighbourList& list, const Kernel& W, std::span<const Kind> kind,
                         std::span<const PairState> state, std::span<const PairMotion<D>> motion,
                         std::span<double> density_rate);

// Stage: eq. 1 integrated exactly along a drift. While positions drift with constant velocities,
// dρ_i/dt = Σ_j m_j v_ij · ∇_i W_ij = d/dt Σ_j m_j W(|x_ij(t)|), so over a drift of Δt
//   ρ_i ← ρ_i + Σ_j m_j [W(|x_ij|) − W(|x_ij − Δt v_ij|)]
// with x the drifted positions. The kick-drift-kick integrator uses this in place of a
// rate × Δt: it keeps ρ a function of the positions, as the pressure forces assume, so the
// scheme stays time-reversible and the energy does not drift (tests/engine/test_integrators).
// The loop runs to the list radius (support + skin): a pair may have left the support.
// `pair_kernel` holds W(|x_ij|) per list entry from the last call: with `cached` (the list has not
// been rebuilt since) it supplies W before the drift, so each pair costs one kernel evaluation and
// the density telescopes exactly; it is refreshed with W after the drift either way. Positions
// and masses come packed (engine/pair_loop.hpp, PositionMass): one load a lane.
template <int D, class Kernel>
void continuity_along_drift(IndexRange range, const NeighbourList& list, const Kernel& W,
                            double list_radius, double dt, double wall_density_floor, bool cached,
                            std::span<const Kind> kind, std::span<const PositionMass> position_mass,
                            std::span<const Vec<D>> velocity, std::span<double> pair_kernel,
                            std::span<double> density);

}  // namespace sph::engine
