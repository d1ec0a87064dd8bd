#pragma once
// δ-SPH's density diffusion rate D_i as the fluid-force stage sums it (engine/stages/
// fluid_forces, density_diffusion), for particles at rest without pressure or viscosity; the
// stage's other outputs are dropped. An empty `gradient` selects Fourtakas's form; a
// `density_mean` makes ρ − ρ̄ the diffused density (Model::diffusion_memory).
#include <vector>

#include "support/fluid_forces.hpp"
#include "support/pair_state.hpp"

namespace sph::test {

template <int D, class Kernel>
std::vector<double> diffusion_rate(const engine::NeighbourList& list, const Kernel& W,
                                   const engine::DensityDiffusion& delta, const std::vector<engine::Kind>& kind,
                                   const std::vector<engine::Vec<D>>& x, const std::vector<double>& mass,
                                   const std::vector<double>& density,
                                   std::span<const engine::Vec<D>> gradient = {},
                                   std::span<const double> density_mean = {}) {
  const std::size_t n = x.size();
  const std::vector<engine::Vec<D>> v(n, engine::Vec<D>::Zero());
  const std::vector<double> zero(n, 0.0);
  std::vector<engine::Vec<D>> acceleration(n);
  std::vector<double> nearest(n), rate(n);
  fluid_forces<D>(list, W, {0.0, delta.eta2}, {}, {}, kind, pair_state<D>(x, mass, density, zero, density_mean),
                  pair_motion<D>(v), gradient, zero, {}, {delta, !gradient.empty(), rate}, acceleration, nearest);
  return rate;
}

}  // namespace sph::test
