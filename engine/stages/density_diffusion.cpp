#include "density_diffusion.hpp"

namespace sph::engine {

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid) target[i] += factor * diffusion_rate[i];
}

}  // namespace sph::engine
