#include "continuity.hpp"

#include <algorithm>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void add_wall_continuity(IndexRange range, const NeighbourList& list, const Kernel& W, std::span<const Kind> kind,
                         std::span<const PairState> state, std::span<const PairMotion<D>> motion,
                         std::span<double> density_rate) {
  const auto term = [&](const Pairs<D>& p) {  // eq. 1
    const auto velocity_j = p.gather(motion);
    BatchVec<D> vij;
    for (int d = 0; d < D; ++d)
      vij[d] = motion[p.i][static_cast<std::size_t>(d)] - velocity_j[static_cast<std::size_t>(d)];
    return p.mass_j * gradient_factor(W, p) * vij.dot(p.xij);
  };
  const auto of_kind = [&](Kind k) { return [&, k](std::size_t i) { return kind[i] == k; }; };
  gather_pairs<D>(range, list, Segment::WallNear, W.support(), state, of_kind(Kind::Fluid), term,
                  [&](std::size_t i, double rate) { if (kind[i] == Kind::Fluid) density_rate[i] += rate; });
  gather_pairs<D>(range, list, Segment::FluidNear, W.support(), state, of_kind(Kind::Wall), term,
                  [&](std::size_t i, double rate) { if (kind[i] == Kind::Wall) density_rate[i] = rate; });
}

template <int D, class Kernel>
void continuity_along_drift(IndexRange range, const NeighbourList& list, const Kernel& W,
                            double list_radius, double dt, double wall_density_floor, bool cached,
                            std::span<const Kind> kind, std::span<const PositionMass> position_mass,
                            std::span<const Vec<D>> velocity, std::span<double> pair_kernel,
                            std::span<double> density) {
  gather_pairs<D>(
      range, list, Segment::Near, list_radius, position_mass, every_particle,
      [&](const Pairs<D>& p) {
        // W before the drift: cached, or at x_ij − Δt v_ij (the velocities gathered only then).
        const auto drifted_back = [&] { return p.xij - dt * (BatchVec<D>(velocity[p.i]) - p.gather(velocity)); };
        const Batch before = cached ? p.load(pair_kernel) : W.W(kernels::square_root(drifted_back().squaredNorm()));
        const Batch after = W.W(p.r);  // 0 for skin entries: W vanishes past its support
        p.store(pair_kernel, after);
        return p.mass_j * (after - before);
      },
      [&](std::size_t i, double increment) {
        if (kind[i] == Kind::Removed) return;
        density[i] += increment;
        if (kind[i] == Kind::Wall) density[i] = std::max(density[i], wall_density_floor);
      });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void add_wall_continuity<D, K>(IndexRange, const NeighbourList&, const K&, std::span<const Kind>,  \
                                          std::span<const PairState>, std::span<const PairMotion<D>>,         \
                                          std::span<double>);                                                 \
  template void continuity_along_drift<D, K>(IndexRange, const NeighbourList&, const K&, double,  \
                                             double, double, bool, std::span<const Kind>,        \
                                             std::span<const PositionMass>, std::span<const Vec<D>>, \
                                             std::span<double>, std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
