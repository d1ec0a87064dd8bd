#include "density_diffusion.hpp"

#include <type_traits>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void density_diffusion(IndexRange range, const NeighbourList& list, const Kernel& W,
                       const DensityDiffusion& diffusion, std::span<const Kind> kind,
                       std::span<const Vec<D>> position, std::span<const double> mass,
                       std::span<const double> density, std::span<const Vec<D>> density_gradient,
                       std::span<double> diffusion_rate) {
  const double scale = 2.0 * diffusion.delta * diffusion.h * diffusion.c0;
  const double hydrostatic = diffusion.rho0 * diffusion.gravity / (diffusion.c0 * diffusion.c0);  // kg/m⁴
  const auto diffuse = [&](auto renormalised) {
    gather_pairs<D>(
        range, list, Segment::FluidNear, W.support(), position,
        [&](std::size_t i) { return kind[i] == Kind::Fluid; },
        [&](const Pairs<D>& p) {
          const Batch density_j = p.gather(density);
          Batch psi = density_j - density[p.i];
          if constexpr (renormalised) {  // − ½ (⟨∇ρ⟩_i + ⟨∇ρ⟩_j) · x_ji, with x_ji = −x_ij
            BatchVec<D> gradient_sum = p.gather(density_gradient);
            gradient_sum += BatchVec<D>(density_gradient[p.i]);
            psi += 0.5 * gradient_sum.dot(p.xij);
          } else {
            psi -= hydrostatic * p.xij[D - 1];
          }
          return -(p.gather(mass) / density_j * psi * gradient_factor(W, p) * p.r2 / (p.r2 + diffusion.eta2));
        },
        [&](std::size_t i, double rate) { diffusion_rate[i] = scale * rate; });
  };
  if (density_gradient.empty()) diffuse(std::false_type{});
  else diffuse(std::true_type{});
}

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid) target[i] += factor * diffusion_rate[i];
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void density_diffusion<D, K>(IndexRange, const NeighbourList&, const K&,             \
                                        const DensityDiffusion&, std::span<const Kind>,         \
                                        std::span<const Vec<D>>, std::span<const double>,       \
                                        std::span<const double>, std::span<const Vec<D>>,       \
                                        std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
