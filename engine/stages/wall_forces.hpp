#pragma once
// Stage: fluid–wall interaction on the pressure kernel, for fluid particles.
//  - Wall pressure (eq. 2 with j a wall particle). Both pressures enter clipped at zero: a wall
//    pushes and never pulls; attraction to the wall is the adhesion stage's job. Without the
//    clip, splash particles in tension were pulled into, and through, the wall (MODEL.md pitfalls).
//  - Wall friction: Morris viscosity (eq. 3) with the wall's ν'. Wall particles are at rest, so it
//    is a linear drag −λ_i v_i, λ_i = −Σ_wall 4 m_j ν' F r² / ((ρ_i + ρ_j)(r² + η²)) ≥ 0
//    (MODEL.md fact 5). Explicit: added to the acceleration (λ_i output is 0). Implicit: λ_i is
//    output and the integrator applies v ← v e^{−λΔt} exactly, stable at any Δt.
//  - With α > 0, Monaghan's artificial viscosity against the wall particles (at rest), explicit.
//  - `tangential`: the drag acts on the velocity's components along the wall only, as a no-slip
//    wall's shear does; the wall's unit normal n_i = −Σ_wall V_j ∇_i W_ij / |…| is written to
//    `drag_normal` for the integrator. Otherwise ν' also damps the motion towards and away from
//    the wall, which a Newtonian liquid's shear stress does not.
#include <span>

#include "engine/model.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/pair_loop.hpp"

namespace sph::engine {

struct WallFriction {
  double nu_wall;  // m²/s
  double eta2;     // m²
  WallDrag drag;
  double alpha = 0, c0 = 0, h = 0;  // artificial viscosity against the wall too, where α > 0
  bool tangential = false;
};

// x, m, ρ and p/ρ² come packed (engine/pair_loop.hpp, PairState): one load a lane.
template <int D, class Kernel>
void wall_forces(IndexRange range, const NeighbourList& list, const Kernel& W,
                 const WallFriction& friction, std::span<const Kind> kind, std::span<const PairState> state,
                 std::span<const Vec<D>> velocity, std::span<Vec<D>> acceleration,
                 std::span<double> drag_rate, std::span<Vec<D>> drag_normal);

}  // namespace sph::engine
