#include "tension_density.hpp"

#include "engine/pair_loop.hpp"

namespace sph::engine {

template <int D>
void tension_density(IndexRange range, const NeighbourList& list,
                     const kernels::CubicSpline<D>& W_tension, std::span<const Kind> kind,
                     std::span<const Vec<D>> position, std::span<const double> mass,
                     std::span<double> tension_density) {
  const double self = W_tension.W(0.0);
  gather_pairs<D>(
      range, list, Segment::FluidWide, W_tension.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) { return p.gather(mass) * W_tension.W(p.r); },
      [&](std::size_t i, double sum) {
        tension_density[i] = kind[i] == Kind::Fluid ? sum + mass[i] * self : 0.0;
      });
}

template void tension_density<2>(IndexRange, const NeighbourList&, const kernels::CubicSpline<2>&,
                                 std::span<const Kind>, std::span<const Vec<2>>,
                                 std::span<const double>, std::span<double>);
template void tension_density<3>(IndexRange, const NeighbourList&, const kernels::CubicSpline<3>&,
                                 std::span<const Kind>, std::span<const Vec<3>>,
                                 std::span<const double>, std::span<double>);

}  // namespace sph::engine
