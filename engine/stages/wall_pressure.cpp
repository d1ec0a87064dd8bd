#include "wall_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void wall_pressure(IndexRange range, const NeighbourList& list, const Kernel& W, const Tait& eos, double gravity,
                   std::span<const Kind> kind, std::span<const Vec<D>> position, std::span<double> density,
                   std::span<double> pressure, std::span<double> pressure_over_density2) {
  // The sums: Σ_f W_wf, Σ_f p_f W_wf and Σ_f ρ_f g (z_f − z_w) W_wf.
  gather_pairs<D>(
      range, list, Segment::FluidNear, W.support(), position, [&](std::size_t i) { return kind[i] == Kind::Wall; },
      [&](const Pairs<D>& pairs) {
        const Batch w = W.W(pairs.r);
        const Batch hydrostatic = -(pairs.gather(density) * gravity * pairs.xij[D - 1] * w);  // g·(x_w − x_f)
        return std::tuple{w, pairs.gather(pressure) * w, hydrostatic};
      },
      [&](std::size_t i, const std::tuple<double, double, double>& sums) {
        if (kind[i] != Kind::Wall) return;
        const auto& [weight, weighted_pressure, hydrostatic] = sums;
        const double p = weight > 0 ? std::max((weighted_pressure + hydrostatic) / weight, 0.0) : 0.0;
        const double rho = eos.rho0 * std::pow(p / eos.b + 1.0, 1.0 / eos.gamma);
        pressure[i] = p;
        density[i] = rho;
        pressure_over_density2[i] = p / (rho * rho);
      });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void wall_pressure<D, K>(IndexRange, const NeighbourList&, const K&, const Tait&, double, \
                                    std::span<const Kind>, std::span<const Vec<D>>, std::span<double>, \
                                    std::span<double>, std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
