#include "density_diffusion.hpp"

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void density_diffusion(IndexRange range, const NeighbourList& list, const Kernel& W,
                       const DensityDiffusion& diffusion, std::span<const Kind> kind,
                       std::span<const Vec<D>> position, std::span<const double> mass,
                       std::span<const double> density, std::span<double> diffusion_rate) {
  const double scale = 2.0 * diffusion.delta * diffusion.h * diffusion.c0;
  const double hydrostatic = diffusion.rho0 * diffusion.gravity / (diffusion.c0 * diffusion.c0);  // kg/m⁴
  gather_pairs<double, D>(
      range, list, Segment::FluidNear, W.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](double& rate, std::size_t i, std::uint32_t j, const Vec<D>& xij, double r2) {
        const double dynamic_difference = density[j] - density[i] - hydrostatic * xij[D - 1];
        rate -= mass[j] / density[j] * dynamic_difference * gradient_factor(W, r2) * r2 / (r2 + diffusion.eta2);
      },
      [&](std::size_t i, double rate) { diffusion_rate[i] = scale * rate; });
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
                                        std::span<const double>, std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
