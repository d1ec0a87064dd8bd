#include "guards.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace sph::engine {

// A double is ±∞ or NaN exactly where its exponent bits are all ones. The range is first tested
// whole with that bit test, which the compiler vectorises (an OR over the block, no early exit),
// and searched value by value only where it fails: the guard runs after every stage, and the
// value-by-value loop with its early exit took 2–3% of a 2D run.
std::size_t first_non_finite(IndexRange range, std::span<const double> values, int width) {
  constexpr std::uint64_t exponent = 0x7FF0000000000000;
  const std::size_t w = static_cast<std::size_t>(width);
  const std::span<const double> block = values.subspan(range.begin * w, (range.end - range.begin) * w);
  std::uint64_t any = 0;
  for (const double v : block) any |= static_cast<std::uint64_t>((std::bit_cast<std::uint64_t>(v) & exponent) == exponent);
  if (any == 0) return no_particle;
  for (std::size_t k = 0; k < block.size(); ++k)
    if (!std::isfinite(block[k])) return range.begin + k / w;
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
