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
  gather_pairs<D>(
      range, list, Segment::FluidNear, W.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) {
        const std::size_t i = p.i;
        const Batch F = gradient_factor(W, p), mass_j = p.gather(mass), density_j = p.gather(density);
        const BatchVec<D> vij = BatchVec<D>(velocity[i]) - p.gather(velocity);
        BatchVec<D> a =
            pressure_term(mass_j, pressure_over_density2[i], p.gather(pressure_over_density2), F) * p.xij;
        if (stress.epsilon > 0) {
          const Batch f = W.W(p.r) / stress.reference_W, f2 = f * f;
          a += pressure_term(mass_j, stress_scale * tension_over_density2[i] * f2 * f2,
                             stress_scale * p.gather(tension_over_density2) * f2 * f2, F) * p.xij;
        }
        if (viscosity.alpha > 0)
          a += artificial_viscosity_term(mass_j, viscosity.alpha, viscosity.c0, viscosity.h, vij.dot(p.xij), p.r2,
                                         density[i], density_j, viscosity.eta2, F) * p.xij;
        else
          a += morris_viscosity_term(mass_j, viscosity.nu, F, p.r2, density[i], density_j, viscosity.eta2) * vij;
        return a;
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
