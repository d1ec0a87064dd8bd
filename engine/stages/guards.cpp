#include "guards.hpp"

#include <cmath>

namespace sph::engine {

std::size_t first_non_finite(IndexRange range, std::span<const double> values, int width) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    for (int d = 0; d < width; ++d)
      if (!std::isfinite(values[i * width + d])) return i;
  return no_particle;
}

template <int D>
std::size_t first_outside(IndexRange range, std::span<const Kind> kind,
                          std::span<const Vec<D>> position, const double* lo, const double* hi) {
  for (std::size_t i = range.begin; i < range.end; ++i) {
    if (kind[i] != Kind::Fluid) continue;
    for (int d = 0; d < D; ++d)
      if (!(position[i][d] >= lo[d] && position[i][d] <= hi[d])) return i;
  }
  return no_particle;
}

template std::size_t first_outside<2>(IndexRange, std::span<const Kind>, std::span<const Vec<2>>,
                                      const double*, const double*);
template std::size_t first_outside<3>(IndexRange, std::span<const Kind>, std::span<const Vec<3>>,
                                      const double*, const double*);

}  // namespace sph::engine
