#include "continuity.hpp"

#include <algorithm>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void continuity(IndexRange range, const NeighbourList& list, const Kernel& W,
                std::span<const Vec<D>> position, std::span<const Vec<D>> velocity,
                std::span<const double> mass, std::span<double> density_rate) {
  gather_pairs<double, D>(
      range, list, Segment::Near, W.support(), position, every_particle,
      [&](double& rate, std::size_t i, std::uint32_t j, const Vec<D>& xij, double r2) {
        rate += mass[j] * gradient_factor(W, r2) * (velocity[i] - velocity[j]).dot(xij);  // eq. 1
      },
      [&](std::size_t i, double rate) { density_rate[i] = rate; });
}

template <int D, class Kernel>
void continuity_along_drift(IndexRange range, const NeighbourList& list, const Kernel& W,
                            double list_radius, double dt, double wall_density_floor, bool cached,
                            std::span<const Kind> kind, std::span<const Vec<D>> position,
                            std::span<const Vec<D>> velocity, std::span<const double> mass,
                            std::span<double> pair_kernel, std::span<double> density) {
  const double support2 = W.support() * W.support();
  gather_pairs<double, D>(
      range, list, Segment::Near, list_radius, position, every_particle,
      [&](double& increment, std::size_t i, std::uint32_t j, const Vec<D>& xij, double r2, std::size_t entry) {
        const double before =
            cached ? pair_kernel[entry] : W.W((xij - dt * (velocity[i] - velocity[j])).norm());
        const double after = r2 < support2 ? W.W(std::sqrt(r2)) : 0.0;  // skin entries: no sqrt
        pair_kernel[entry] = after;
        increment += mass[j] * (after - before);
      },
      [&](std::size_t i, double increment) {
        if (kind[i] == Kind::Removed) return;
        density[i] += increment;
        if (kind[i] == Kind::Wall) density[i] = std::max(density[i], wall_density_floor);
      });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void continuity<D, K>(IndexRange, const NeighbourList&, const K&,                    \
                                 std::span<const Vec<D>>, std::span<const Vec<D>>,              \
                                 std::span<const double>, std::span<double>);                \
  template void continuity_along_drift<D, K>(IndexRange, const NeighbourList&, const K&, double,  \
                                             double, double, bool, std::span<const Kind>,        \
                                             std::span<const Vec<D>>, std::span<const Vec<D>>,   \
                                             std::span<const double>, std::span<double>,         \
                                             std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
