#include "continuity.hpp"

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

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void continuity<D, K>(IndexRange, const NeighbourList&, const K&,                    \
                                 std::span<const Vec<D>>, std::span<const Vec<D>>,              \
                                 std::span<const double>, std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
