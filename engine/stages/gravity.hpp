#pragma once
// Stage: gravity, g along −e_{D−1}, added to the fluid particles' acceleration.
#include <span>

#include "engine/particles.hpp"

namespace sph::engine {

template <int D>
void gravity(IndexRange range, double g, std::span<const Kind> kind, std::span<Vec<D>> acceleration) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid) acceleration[i][D - 1] -= g;
}

}  // namespace sph::engine
