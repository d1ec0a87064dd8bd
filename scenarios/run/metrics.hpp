#pragma once
// What a run's summary reports of its final state beside the scene's own measurements.
#include <nlohmann/json.hpp>

#include "engine/simulation.hpp"

namespace sph::scenarios {

// Throughput, for setting beside other codes: particle-steps per second, neighbours within the
// pressure kernel's support per fluid particle (and within the cohesion kernel's, if any), and
// the pair interactions per second of the pairwise loops at the final state's neighbour counts.
template <int D>
nlohmann::json performance_json(const engine::Simulation<D>& sim, double wall_time);

// The final state's health: the largest relative density error of a fluid particle, the closest
// fluid pair over dx, the fraction of fluid particles with a fluid neighbour closer than dx/2
// (clumped: one close pair can be a transient collision, many are the pairing instability), the
// largest speed.
template <int D>
nlohmann::json final_state_json(const engine::Simulation<D>& sim);

// How often each criterion limited the time step.
template <int D>
nlohmann::json dt_limits_json(const engine::Simulation<D>& sim);

}  // namespace sph::scenarios
