#pragma once
// Stage: the continuity equation (eq. 1), dρ_i/dt = Σ_j m_j v_ij · ∇_i W_ij, for fluid particles
// (fluid and wall neighbours) and wall particles (fluid neighbours: the dynamic boundary
// condition lets wall density, hence wall pressure, rise as fluid approaches).
#include <span>

#include "engine/neighbour_list.hpp"

namespace sph::engine {

template <int D, class Kernel>
void continuity(IndexRange range, const NeighbourList& list, const Kernel& W,
                std::span<const Vec<D>> position, std::span<const Vec<D>> velocity,
                std::span<const double> mass, std::span<double> density_rate);

}  // namespace sph::engine
