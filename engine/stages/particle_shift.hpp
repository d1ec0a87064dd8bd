#pragma once
// Stages: particle shifting (Lind et al. 2012, with the anti-clumping term of Sun et al. 2017's
// δ+-SPH), which moves fluid particles down their concentration gradient so that pairs and
// clumps open up, at the end of a step:
//   δr_i = −A h |v_i| Δt Σ_j [1 + R (W_ij/W(dx))⁴] V_j ∇_i W_ij,   R = 0.2,
// capped at `max_shift` (a tenth of dx). The diffusion coefficient A h |v_i| Δt (Skillen et
// al. 2013) scales with the particle's own advection, so a liquid at rest is never shifted.
// Free surfaces: the concentration C_i = Σ_j V_j W_ij (self included; wall partners count, as
// the wall fills the kernel) is ≈ 1 inside the liquid. Where C_i < `interior` the particle is near
// a free surface and only the shift's component across ∇C (along the surface) is kept, so the
// surface is neither pushed out nor pulled in; where C_i < `isolated` (splash) it is not shifted.
// Shifting the surface outwards, the simple form's flaw, does work against the cohesion and
// feeds an oscillating drop. The density follows the shift: it is the kernel sum with each
// particle's offset (stages/continuity.hpp), re-evaluated at the new positions next step.
// `particle_shift` computes the shifts from the positions; `apply_shift` moves the particles,
// after every stage that reads the positions of this step.
#include <span>

#include "engine/neighbour_list.hpp"

namespace sph::engine {

// With `gate` > 0 only particles with a fluid partner closer than `gate` are shifted (the nearest
// fluid partner comes from the fluid-force stage, which visits the same pairs at the same
// positions in kick-drift-kick, and at the step's starting positions in Verlet): the shift opens
// pairs where they form and leaves a liquid without pairs (a drop at rest or oscillating)
// untouched, its surface included, at no cost for the particles it leaves alone.
struct ParticleShift {
  double coefficient;   // A
  double reference_W;   // W(dx)
  double max_shift;     // m
  double gate = 0.0;    // m, 0 = every particle
  double interior = 0.95, isolated = 0.5;  // C thresholds
};

template <int D, class Kernel>
void particle_shift(IndexRange range, const NeighbourList& list, const Kernel& W, const ParticleShift& shift, double dt,
                    std::span<const Kind> kind, std::span<const Vec<D>> position, std::span<const Vec<D>> velocity,
                    std::span<const double> mass, std::span<const double> density,
                    std::span<const double> nearest_fluid_partner, std::span<Vec<D>> displacement);

template <int D>
void apply_shift(IndexRange range, std::span<const Kind> kind, std::span<const Vec<D>> displacement,
                 std::span<Vec<D>> position);

}  // namespace sph::engine
