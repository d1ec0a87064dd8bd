#pragma once
// Stage inputs packed as the engine packs them each step (engine/pair_loop.hpp, PairState and
// PairMotion).
#include <vector>

#include "engine/pair_loop.hpp"

namespace sph::test {

template <int D>
std::vector<engine::PairState> pair_state(const std::vector<engine::Vec<D>>& x, const std::vector<double>& mass,
                                          const std::vector<double>& density,
                                          const std::vector<double>& pressure_over_density2,
                                          std::span<const double> density_mean = {}) {
  std::vector<engine::PairState> state(x.size());
  engine::pack_pair_state<D>({0, x.size()}, x, mass, density, pressure_over_density2, density_mean, state);
  return state;
}

template <int D>
std::vector<engine::PairMotion<D>> pair_motion(const std::vector<engine::Vec<D>>& velocity) {
  std::vector<engine::PairMotion<D>> motion(velocity.size());
  engine::pack_pair_motion<D>({0, velocity.size()}, velocity, motion);
  return motion;
}

}  // namespace sph::test
