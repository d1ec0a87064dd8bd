#pragma once
// Relaxation of a drop before a run: the drop alone (no wall, no gravity, at rest), damped by
// v ← v e^{−ζΔt} with ζ = 5 / duration, so its particles settle into the arrangement and density
// its own forces want (the cohesion compresses the liquid slightly until the Tait pressure
// balances it) and a run does not start with a breathing oscillation. Returns the relaxed
// particles at rest, re-numbered 0..n−1 in their original order.
#include "engine/model.hpp"
#include "engine/particles.hpp"

namespace sph::scenarios {

template <int D>
engine::Particles<D> relax_drop(const engine::Particles<D>& drop, engine::Model model, double duration);

// Appends `from` to `to` in id order, so ids stay 0..n−1.
template <int D>
void append_particles(engine::Particles<D>& to, const engine::Particles<D>& from);

}  // namespace sph::scenarios
