#pragma once
// Stage: the tension density of eq. 5, ρ̃_i = Σ_j m_j W̃_ij over fluid particles, self term
// included, on the cohesion kernel (cubic B-spline, h̃ = 1.8 h). Needed by the general cohesion
// form and for diagnostics; the cancelled form does without it (MODEL.md fact 1).
#include <span>

#include "engine/neighbour_list.hpp"
#include "kernels/cubic_spline.hpp"

namespace sph::engine {

template <int D>
void tension_density(IndexRange range, const NeighbourList& list,
                     const kernels::CubicSpline<D>& W_tension, std::span<const Kind> kind,
                     std::span<const Vec<D>> position, std::span<const double> mass,
                     std::span<double> tension_density);

}  // namespace sph::engine
