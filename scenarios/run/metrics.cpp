#include "metrics.hpp"

#include "engine/diagnostics.hpp"

#include <cmath>
#include <limits>

namespace sph::scenarios {

template <int D>
nlohmann::json performance_json(const engine::Simulation<D>& sim, double wall_time) {
  const auto& p = sim.particles();
  const double fluid = static_cast<double>(p.count(engine::Kind::Fluid));
  const double near = engine::fluid_pairs_within(sim, engine::Segment::Near, sim.model().narrow_support());
  const double wide = engine::cohesion_pairs(sim);
  const double steps = static_cast<double>(sim.steps());
  return {{"particle_steps_per_s", wall_time > 0 ? p.size() * steps / wall_time : 0.0},
          {"neighbours_per_fluid_particle", fluid > 0 ? near / fluid : 0.0},
          {"cohesion_neighbours_per_fluid_particle", fluid > 0 ? wide / fluid : 0.0},
          {"pairs_per_s", wall_time > 0 ? (near + wide) * steps / wall_time : 0.0}};
}

template <int D>
nlohmann::json final_state_json(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  double density_error = 0, speed2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    density_error = std::max(density_error, std::abs(p.density[i] / sim.model().rho0 - 1.0));
    speed2 = std::max(speed2, p.velocity[i].squaredNorm());
  }
  const double closest2 = engine::nearest_fluid_pair2(sim);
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
