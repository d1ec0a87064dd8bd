#include "density_diffusion.hpp"

#include <cmath>

namespace sph::engine {

void apply_density_diffusion(IndexRange range, double factor, std::span<const Kind> kind,
                             std::span<const double> diffusion_rate, std::span<double> target) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid) target[i] += factor * diffusion_rate[i];
}

void update_density_mean(IndexRange range, double dt, double memory_time, std::span<const double> density,
                         std::span<double> density_mean) {
  const double weight = -std::expm1(-dt / memory_time);
  for (std::size_t i = range.begin; i < range.end; ++i) density_mean[i] += weight * (density[i] - density_mean[i]);
}

}  // namespace sph::engine
