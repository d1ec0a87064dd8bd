#pragma once
// The fluid-force stage (engine/stages/fluid_forces.hpp) run as the engine runs it, from the
// inputs of the tests' small scenes packed as the engine packs them each step (PairState and
// PairMotion, support/pair_state.hpp; ⟨∇ρ⟩ apart, empty for none): the fluid particles' clusters at the kernel's support,
// their records, the sums reset from the fields' extremes, the pairs in one range, the outputs
// collected. Non-fluid particles get zero (+∞ for the nearest partner), as in the engine.
// `ranges` > 1 splits the clusters into that many ranges and runs them last first.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/cluster_list.hpp"
#include "engine/stages/fluid_forces.hpp"

namespace sph::test {

template <int D, class Kernel>
void fluid_forces(const engine::NeighbourList& list, const Kernel& W, const engine::ViscosityModel& viscosity,
                  const engine::ArtificialStress& stress, const engine::TensileControl& control,
                  std::span<const engine::Kind> kind, std::span<const engine::PairState> state,
                  std::span<const engine::PairMotion<D>> motion, std::span<const engine::Vec<D>> density_gradient,
                  std::span<const double> pressure,
                  std::span<const double> tension_over_density2, const engine::DiffusionPart<D>& diffusion,
                  std::span<engine::Vec<D>> acceleration, std::span<double> nearest_fluid_partner,
                  std::span<double> density_rate = {}, std::size_t ranges = 1) {
  using namespace engine;
  const std::size_t n = kind.size();
  std::vector<Vec<D>> x(n), v(n), gradient(n);
  std::vector<double> mass(n), density(n), p_rho2(n), mean(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d)
      x[i][d] = state[i][d], v[i][d] = motion[i][d], gradient[i][d] = density_gradient.empty() ? 0.0 : density_gradient[i][d];
    using F = PairStateField<D>;
    mass[i] = state[i][F::mass], density[i] = state[i][F::density], p_rho2[i] = state[i][F::pressure_over_density2];
    mean[i] = density[i] - state[i][F::diffused_density];  // ρ̄, so that the packed ρ − ρ̄ is the record's diffused density
  }
  ClusterList clusters;
  build_cluster_list<D>(x, kind, 0.5 * W.support(), W.support(), clusters);  // any edge gives every pair
  const std::size_t nc = clusters.clusters();
  std::vector<ClusterRecord<D>> records(nc);
  std::vector<ClusterFluidState<D>> fields(nc);
  pack_cluster_records<D>({0, nc}, clusters, x, mass, records);
  const FluidExtremes extremes = pack_cluster_fluid_state<D>(
      {0, nc}, clusters, mass, density, p_rho2, mean, pressure, tension_over_density2, v,
      diffusion.renormalised ? std::span<const Vec<D>>(gradient) : std::span<const Vec<D>>(), fields);
  FluidForceSums<D> sums;
  reset_fluid_force_sums<D>(clusters, W, viscosity, stress, control, diffusion, !density_rate.empty(), extremes, sums);
  const std::size_t chunk = (nc + ranges - 1) / ranges;
  for (std::size_t r = ranges; r-- > 0;)
    engine::fluid_forces<D>({std::min(nc, r * chunk), std::min(nc, (r + 1) * chunk)}, clusters, W, viscosity, stress,
                            control, diffusion, !density_rate.empty(), std::span<const ClusterRecord<D>>(records),
                            std::span<const ClusterFluidState<D>>(fields), sums);
  for (std::size_t i = 0; i < n; ++i) {
    acceleration[i].setZero(), nearest_fluid_partner[i] = std::numeric_limits<double>::infinity();
    if (!density_rate.empty()) density_rate[i] = 0.0;
    if (!diffusion.rate.empty()) diffusion.rate[i] = 0.0;
  }
  collect_fluid_forces<D>({0, nc}, clusters, list, W, control, diffusion, std::span<const ClusterFluidState<D>>(fields),
                          sums, acceleration, nearest_fluid_partner, density_rate);
}

}  // namespace sph::test
