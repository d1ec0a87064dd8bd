#include "fluid_forces.hpp"

#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void fluid_forces(IndexRange range, const NeighbourList& list, const Kernel& W,
                  const ViscosityModel& viscosity, const ArtificialStress& stress, std::span<const Kind> kind,
                  std::span<const Vec<D>> position, std::span<const Vec<D>> velocity,
                  std::span<const double> mass, std::span<const double> density,
                  std::span<const double> pressure_over_density2, std::span<const double> tension_over_density2,
                  std::span<Vec<D>> acceleration) {
  const double stress_scale = -stress.epsilon;  // R = ε |min(p, 0)|/ρ² = −ε min(p, 0)/ρ²
  gather_pairs<Vec<D>, D>(
      range, list, Segment::FluidNear, W.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](Vec<D>& a, std::size_t i, std::uint32_t j, const Vec<D>& xij, double r2) {
        const double F = gradient_factor(W, r2);
        const Vec<D> vij = velocity[i] - velocity[j];
        a += pressure_term(mass[j], pressure_over_density2[i], pressure_over_density2[j], F) * xij;
        if (stress.epsilon > 0) {
          const double f = W.W(std::sqrt(r2)) / stress.reference_W, f2 = f * f;
          a += pressure_term(mass[j], stress_scale * tension_over_density2[i] * f2 * f2,
                             stress_scale * tension_over_density2[j] * f2 * f2, F) * xij;
        }
        if (viscosity.alpha > 0)
          a += artificial_viscosity_term(mass[j], viscosity.alpha, viscosity.c0, viscosity.h, vij.dot(xij), r2,
                                         density[i], density[j], viscosity.eta2, F) * xij;
        else
          a += morris_viscosity_term(mass[j], viscosity.nu, F, r2, density[i], density[j], viscosity.eta2) * vij;
      },
      [&](std::size_t i, const Vec<D>& a) { acceleration[i] = a; });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void fluid_forces<D, K>(IndexRange, const NeighbourList&, const K&,                  \
                                   const ViscosityModel&, const ArtificialStress&,              \
                                   std::span<const Kind>, std::span<const Vec<D>>,              \
                                   std::span<const Vec<D>>, std::span<const double>,            \
                                   std::span<const double>, std::span<const double>,            \
                                   std::span<const double>, std::span<Vec<D>>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
