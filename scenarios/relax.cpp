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
    to.density_mean.back() = from.density_mean[i];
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
  model.dt_floor = 0.0;  // the floor guards the run; a damped relaxation from rest may step below it
  model.escape = engine::EscapePolicy::Stop;
  engine::Simulation<D> sim(at_rest, model);
  while (sim.time() < duration) sim.step();
  spdlog::debug("relaxed the drop for {:.3g} s in {} steps", duration, sim.steps());
  engine::Particles<D> relaxed;
  append_particles<D>(relaxed, sim.particles());
  for (std::size_t i = 0; i < relaxed.size(); ++i) {
    relaxed.velocity[i].setZero();
    relaxed.velocity_previous[i].setZero();
    relaxed.density_previous[i] = relaxed.density_mean[i] = relaxed.density[i];
  }
  return relaxed;
}

template <int D>
void relax_drops(engine::Particles<D>& particles, const std::vector<DropRelaxation<D>>& drops) {
  for (const auto& drop : drops) {
    if (drop.duration <= 0.0) continue;
    engine::Particles<D> alone;
    for (std::size_t i = drop.first; i < drop.first + drop.count; ++i)
      alone.add(particles.kind[i], particles.mass[i], particles.position[i], particles.velocity[i], particles.density[i]);
    const engine::Particles<D> relaxed = relax_drop<D>(alone, drop.model, drop.duration);
    for (std::size_t k = 0; k < drop.count; ++k) {
      const std::size_t i = drop.first + k;
      particles.position[i] = relaxed.position[k];
      particles.density[i] = relaxed.density[k];
      particles.density_previous[i] = relaxed.density_previous[k];
      particles.density_mean[i] = relaxed.density_mean[k];
      particles.velocity[i] = particles.velocity_previous[i] = drop.velocity(relaxed.position[k]);
    }
  }
}

template engine::Particles<2> relax_drop<2>(const engine::Particles<2>&, engine::Model, double);
template engine::Particles<3> relax_drop<3>(const engine::Particles<3>&, engine::Model, double);
template void relax_drops<2>(engine::Particles<2>&, const std::vector<DropRelaxation<2>>&);
template void relax_drops<3>(engine::Particles<3>&, const std::vector<DropRelaxation<3>>&);
template void append_particles<2>(engine::Particles<2>&, const engine::Particles<2>&);
template void append_particles<3>(engine::Particles<3>&, const engine::Particles<3>&);

}  // namespace sph::scenarios
