#include "metrics.hpp"

#include "engine/diagnostics.hpp"

#include <cmath>
#include <limits>

namespace sph::scenarios {

template <int D>
nlohmann::json performance_json(const engine::Simulation<D>& sim, double wall_time) {
  const auto& p = sim.particles();
  const auto& list = sim.neighbours();
  const double narrow2 = std::pow(sim.model().narrow_support(), 2), wide2 = std::pow(sim.model().wide_support(), 2);
  double near = 0, wide = 0, fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    fluid += 1;
    for (auto j : list.of(i, engine::Segment::Near)) near += (p.position[i] - p.position[j]).squaredNorm() < narrow2;
    if (sim.model().cohesion)
      for (auto j : list.of(i, engine::Segment::FluidWide)) wide += (p.position[i] - p.position[j]).squaredNorm() < wide2;
  }
  const double steps = static_cast<double>(sim.steps());
  return {{"particle_steps_per_s", wall_time > 0 ? p.size() * steps / wall_time : 0.0},
          {"neighbours_per_fluid_particle", fluid > 0 ? near / fluid : 0.0},
          {"cohesion_neighbours_per_fluid_particle", fluid > 0 ? wide / fluid : 0.0},
          {"pairs_per_s", wall_time > 0 ? (near + wide) * steps / wall_time : 0.0}};
}

template <int D>
nlohmann::json final_state_json(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  const auto& list = sim.neighbours();
  double density_error = 0, closest2 = std::numeric_limits<double>::infinity(), speed2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    density_error = std::max(density_error, std::abs(p.density[i] / sim.model().rho0 - 1.0));
    speed2 = std::max(speed2, p.velocity[i].squaredNorm());
    double nearest2 = std::numeric_limits<double>::infinity();
    for (auto j : list.of(i, engine::Segment::FluidNear)) nearest2 = std::min(nearest2, (p.position[i] - p.position[j]).squaredNorm());
    closest2 = std::min(closest2, nearest2);
  }
  return {{"max_density_error", density_error},
          {"min_pair_distance_over_dx", std::isfinite(closest2) ? nlohmann::json(std::sqrt(closest2) / sim.model().dx) : nlohmann::json(nullptr)},
          {"clumped_fraction", engine::clumped_fraction(sim)},  // the impact probe's measure too
          {"max_speed_m_per_s", std::sqrt(speed2)}};
}

template <int D>
nlohmann::json dt_limits_json(const engine::Simulation<D>& sim) {
  nlohmann::json limits = nlohmann::json::object();
  for (int c = 0; c < engine::criterion_count; ++c)
    if (sim.limit_counts()[c]) limits[std::string(engine::to_string(static_cast<engine::Criterion>(c)))] = sim.limit_counts()[c];
  return limits;
}

template nlohmann::json performance_json<2>(const engine::Simulation<2>&, double);
template nlohmann::json performance_json<3>(const engine::Simulation<3>&, double);
template nlohmann::json final_state_json<2>(const engine::Simulation<2>&);
template nlohmann::json final_state_json<3>(const engine::Simulation<3>&);
template nlohmann::json dt_limits_json<2>(const engine::Simulation<2>&);
template nlohmann::json dt_limits_json<3>(const engine::Simulation<3>&);

}  // namespace sph::scenarios
