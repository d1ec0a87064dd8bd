#include "cohesion.hpp"

#include "attraction.hpp"

namespace sph::engine {

template <int D>
void cohesion(IndexRange range, const NeighbourList& list, const kernels::CubicSpline<D>& W_tension,
              double k, std::span<const Kind> kind, std::span<const Vec<D>> position,
              std::span<const double> mass, std::span<Vec<D>> acceleration) {
  attraction<D>(range, list, Segment::FluidWide, W_tension, k, kind, position, mass, acceleration);
}

template <int D>
void cohesion_from_tension_density(IndexRange range, const NeighbourList& list,
                                   const kernels::CubicSpline<D>& W_tension, double k,
                                   std::span<const Kind> kind, std::span<const Vec<D>> position,
                                   std::span<const double> mass,
                                   std::span<const double> tension_density,
                                   std::span<Vec<D>> acceleration) {
  auto p_over_rho2 = [&](std::size_t n) {  // p̃/ρ̃² with p̃ = −k ρ̃² (eq. 5)
    const double rho = tension_density[n];
    return (-k * rho * rho) / (rho * rho);
  };
  gather_pairs<Vec<D>, D>(
      range, list, Segment::FluidWide, W_tension.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](Vec<D>& a, std::size_t i, std::uint32_t j, const Vec<D>& xij, double r2) {
        a += -mass[j] * (p_over_rho2(i) + p_over_rho2(j)) * gradient_factor(W_tension, r2) * xij;
      },
      [&](std::size_t i, const Vec<D>& a) { acceleration[i] = a; });
}

#define SPH_INSTANTIATE(D)                                                                       \
  template void cohesion<D>(IndexRange, const NeighbourList&, const kernels::CubicSpline<D>&,    \
                            double, std::span<const Kind>, std::span<const Vec<D>>,             \
                            std::span<const double>, std::span<Vec<D>>);                        \
  template void cohesion_from_tension_density<D>(                                                \
      IndexRange, const NeighbourList&, const kernels::CubicSpline<D>&, double,                  \
      std::span<const Kind>, std::span<const Vec<D>>, std::span<const double>,                   \
      std::span<const double>, std::span<Vec<D>>);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)

}  // namespace sph::engine
