#include "wall_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

namespace {
struct Extrapolation {
  double weight = 0.0;       // Σ_f W_wf
  double pressure = 0.0;     // Σ_f p_f W_wf
  double hydrostatic = 0.0;  // Σ_f ρ_f g (z_f − z_w) W_wf
};
}  // namespace

template <int D, class Kernel>
void wall_pressure(IndexRange range, const NeighbourList& list, const Kernel& W, const Tait& eos, double gravity,
                   std::span<const Kind> kind, std::span<const Vec<D>> position, std::span<double> density,
                   std::span<double> pressure, std::span<double> pressure_over_density2) {
  gather_pairs<Extrapolation, D>(
      range, list, Segment::FluidNear, W.support(), position, [&](std::size_t i) { return kind[i] == Kind::Wall; },
      [&](Extrapolation& e, std::size_t, std::uint32_t j, const Vec<D>& xij, double r2) {
        const double w = W.W(std::sqrt(r2));
        e.weight += w;
        e.pressure += pressure[j] * w;
        e.hydrostatic -= density[j] * gravity * xij[D - 1] * w;  // g·(x_w − x_f) = g (z_f − z_w)
      },
      [&](std::size_t i, const Extrapolation& e) {
        if (kind[i] != Kind::Wall) return;
        const double p = e.weight > 0 ? std::max((e.pressure + e.hydrostatic) / e.weight, 0.0) : 0.0;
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
