#pragma once
// Stage: the optional fluid–wall adhesion (the paper's Fig. 6: the wall pulls the rebounding
// drop back). The law mirrors cohesion with the wall as partner and a shorter range:
//   a_i = 2 k_a Σ_wall m_j ∇_i W_a(r_ij),  W_a the cubic B-spline with the pressure kernel's h,
// so it acts within the fluid–wall neighbour segment. k_a is set by the scene's adhesion object.
#include <span>

#include "engine/neighbour_list.hpp"
#include "kernels/cubic_spline.hpp"

namespace sph::engine {

template <int D>
void adhesion(IndexRange range, const NeighbourList& list, const kernels::CubicSpline<D>& W_adhesion,
              double k_adhesion, std::span<const Kind> kind, std::span<const Vec<D>> position,
              std::span<const double> mass, std::span<Vec<D>> acceleration);

}  // namespace sph::engine
