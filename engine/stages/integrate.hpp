#pragma once
// Stages: the time integrators (MODEL.md "Time integration"). Fluid particles move; wall
// particles only update their density, which never drops below ρ0 (a wall never goes into
// tension; the dynamic boundary condition's usual floor).
//
// The wall drag −λv enters every velocity update through the exact solution of
// dv/dt = a − λv over a time τ:  v ← v e^{−λτ} + a τ φ1(λτ),  φ1(z) = (1 − e^{−z})/z.
// With λ = 0 (explicit drag, or no wall) this is the plain update. A non-empty `drag_normal`
// (the wall's unit normal per fluid particle, WallFriction::tangential) confines the drag to the
// velocity's tangential components.
#include <span>

#include "engine/particles.hpp"

namespace sph::engine {

// Monaghan (1989) Verlet: v^{n+1} = v^{n−1} + 2Δt a^n, x^{n+1} = x^n + Δt v^n + ½Δt² a^n,
// ρ^{n+1} = ρ^{n−1} + 2Δt ρ̇^n; the corrector step uses v^n and ρ^n in place of the n−1 values
// and Δt in place of 2Δt, so the two leapfrog sequences do not decouple.
template <int D>
void verlet_update(IndexRange range, double dt, bool corrector, double wall_density_floor,
                   std::span<const Kind> kind, std::span<const Vec<D>> acceleration,
                   std::span<const double> density_rate, std::span<const double> drag_rate,
                   std::span<const Vec<D>> drag_normal, std::span<Vec<D>> position, std::span<Vec<D>> velocity,
                   std::span<Vec<D>> velocity_previous, std::span<double> density,
                   std::span<double> density_previous);

// Kick-drift-kick (velocity Verlet). Density is a position-like variable: it drifts with the
// positions (stages/continuity.hpp, continuity_along_drift), so the pressure that drives the
// closing kick belongs to the same instant as the positions.
//   open:    v^{n+½} = v^n + ½Δt a^n (with drag);  x^{n+1} = x^n + Δt v^{n+½}
//   density: eq. 1 integrated exactly along that drift
//   close:   v^{n+1} = v^{n+½} + ½Δt a^{n+1} (with drag)
template <int D>
void kdk_open(IndexRange range, double dt, std::span<const Kind> kind,
              std::span<const Vec<D>> acceleration, std::span<const double> drag_rate,
              std::span<const Vec<D>> drag_normal, std::span<Vec<D>> position, std::span<Vec<D>> velocity);

template <int D>
void kdk_close(IndexRange range, double dt, std::span<const Kind> kind,
               std::span<const Vec<D>> acceleration, std::span<const double> drag_rate,
               std::span<const Vec<D>> drag_normal, std::span<Vec<D>> velocity);

// Sums the force stages' separate outputs (they run concurrently, so each has its own array).
template <int D>
void sum_accelerations(IndexRange range, std::span<const std::span<const Vec<D>>> contributions,
                       std::span<Vec<D>> total);

}  // namespace sph::engine
