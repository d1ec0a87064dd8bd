#include "relax.hpp"

#include <spdlog/spdlog.h>

#include "engine/simulation.hpp"

namespace sph::scenarios {

template <int D>
void append_particles(engine::Particles<D>& to, const engine::Particles<D>& from) {
  std::vector<std::size_t> by_id(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) by_id[from.id[i]] = i;
  for (std::size_t i : by_id) {
    to.add(from.kind[i], from.mass[i], from.position[i], from.velocity[i], from.density[i]);
    to.density_previous.back() = from.density_previous[i];
    to.velocity_previous.back() = from.velocity_previous[i];
  }
}

template <int D>
engine::Particles<D> relax_drop(const engine::Particles<D>& drop, engine::Model model, double duration) {
  engine::Particles<D> at_rest = drop;
  for (auto& v : at_rest.velocity) v.setZero();
  for (auto& v : at_rest.velocity_previous) v.setZero();
  if (duration <= 0.0) return at_rest;
  model.wall = false;
  model.adhesion = false;
  model.gravity = 0.0;
  model.damping_rate = 5.0 / duration;
  model.fixed_dt = 0.0;
  model.escape = engine::EscapePolicy::Stop;
  engine::Simulation<D> sim(at_rest, model);
  while (sim.time() < duration) sim.step();
  spdlog::debug("relaxed the drop for {:.3g} s in {} steps", duration, sim.steps());
  engine::Particles<D> relaxed;
  append_particles<D>(relaxed, sim.particles());
  for (std::size_t i = 0; i < relaxed.size(); ++i) {
    relaxed.velocity[i].setZero();
    relaxed.velocity_previous[i].setZero();
    relaxed.density_previous[i] = relaxed.density[i];
  }
  return relaxed;
}

template engine::Particles<2> relax_drop<2>(const engine::Particles<2>&, engine::Model, double);
template engine::Particles<3> relax_drop<3>(const engine::Particles<3>&, engine::Model, double);
template void append_particles<2>(engine::Particles<2>&, const engine::Particles<2>&);
template void append_particles<3>(engine::Particles<3>&, const engine::Particles<3>&);

}  // namespace sph::scenarios
