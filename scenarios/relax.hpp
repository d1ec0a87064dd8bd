#pragma once
// Relaxation of a drop before a run: the drop alone (no wall, no gravity, at rest), damped by
// v ← v e^{−ζΔt} with ζ = 5 / duration, so its particles settle into the arrangement and density
// its own forces want (the cohesion compresses the liquid slightly until the Tait pressure
// balances it) and a run does not start with a breathing oscillation. A scene declares it
// (SceneSetup::relaxations) and the runner runs it before the run loop, so building a scene runs
// no simulation.
#include <functional>
#include <vector>

#include "engine/model.hpp"
#include "engine/particles.hpp"

namespace sph::scenarios {

// Returns the relaxed particles at rest, re-numbered 0..n−1 in their original order.
template <int D>
engine::Particles<D> relax_drop(const engine::Particles<D>& drop, engine::Model model, double duration);

// One drop of a scene to relax: its particles, the model it relaxes under (relax_drop turns off
// the wall, adhesion and gravity), for how long, and the initial velocity field it is given
// afterwards (the scene gives it at build time too, so an unrelaxed scene starts moving the same way).
template <int D>
struct DropRelaxation {
  std::size_t first = 0, count = 0;  // the drop's particles, by index in the scene's particles
  engine::Model model;
  double duration = 0.0;             // s; 0 = the drop starts as laid out
  std::function<engine::Vec<D>(const engine::Vec<D>&)> velocity;
};

// Relaxes each drop in place (positions, densities) and sets its velocity field anew.
template <int D>
void relax_drops(engine::Particles<D>& particles, const std::vector<DropRelaxation<D>>& drops);

// Appends `from` to `to` in id order, so ids stay 0..n−1.
template <int D>
void append_particles(engine::Particles<D>& to, const engine::Particles<D>& from);

}  // namespace sph::scenarios
