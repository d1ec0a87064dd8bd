#pragma once
// Stage: van der Waals cohesion between fluid particles only (eq. 6 second term, eq. 5
// p̃ = −k ρ̃²), on the cubic B-spline with h̃ = 1.8 h. The wall takes no part (MODEL.md fact 2).
//   cancelled form:  a_i = 2k Σ_j m_j ∇_i W̃_ij           (p̃/ρ̃² = −k, MODEL.md fact 1)
//   general form:    a_i = −Σ_j m_j (p̃_i/ρ̃_i² + p̃_j/ρ̃_j²) ∇_i W̃_ij, needs ρ̃ first.
// Both give the same force for the quadratic law; the general one is the template for any other.
// The cancelled form runs once per pair on the cluster list (cohesion_once_per_pair); its
// full-list form, each pair seen from both sides, is attraction.hpp's. `cohesion` adds the liquid's own tension
// `tension_over_density2` (min(p, 0)/ρ² of the Tait equation, TaitTension::TensionKernel) to
// p̃/ρ̃²: it then acts through W̃, whose W̃'' < 0 for r < 1.2 h holds close pairs apart, instead of
// through the pressure kernel. The general form takes it too, or an empty span for none.
#include <span>

#include "engine/cluster_list.hpp"
#include "engine/fixed_point_sum.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/pair_loop.hpp"
#include "kernels/cubic_spline.hpp"

namespace sph::engine {

template <int D>
void cohesion(IndexRange range, const NeighbourList& list, const kernels::CubicSpline<D>& W_tension,
              double k, std::span<const Kind> kind, std::span<const Vec<D>> position,
              std::span<const double> mass, std::span<const double> tension_over_density2,
              std::span<Vec<D>> acceleration);

// The cancelled form once per pair, over the cluster list (engine/cluster_loop.hpp): each fluid
// pair adds 2k m_j ∇_i W̃_ij to i and 2k m_i ∇_j W̃_ji = −2k m_i ∇_i W̃_ij to j, into `sums` (fixed
// point, indexed by cluster slot, so the result does not depend on the thread count). Reset
// `sums` with cohesion_sum_bound first; once every range has run, collect_cohesion writes a_i.
template <int D>
void cohesion_once_per_pair(IndexRange clusters, const ClusterList& list, const kernels::CubicSpline<D>& W_tension,
                            double k, std::span<const ClusterRecord<D>> records, FixedPointSum<D>& sums);
// A bound on every term and partial sum of it: 2k max(m) max|dW̃| times the most pairs a
// particle can be in.
template <int D>
double cohesion_sum_bound(const ClusterList& list, const kernels::CubicSpline<D>& W_tension, double k,
                          std::span<const Kind> kind, std::span<const double> mass);
// a_i of the members of `clusters` from the sums; other particles' entries are left as they are.
template <int D>
void collect_cohesion(IndexRange clusters, const ClusterList& list, const FixedPointSum<D>& sums,
                      std::span<Vec<D>> acceleration);

template <int D>
void cohesion_from_tension_density(IndexRange range, const NeighbourList& list,
                                   const kernels::CubicSpline<D>& W_tension, double k,
                                   std::span<const Kind> kind, std::span<const Vec<D>> position,
                                   std::span<const double> mass,
                                   std::span<const double> tension_density,
                                   std::span<const double> tension_over_density2,
                                   std::span<Vec<D>> acceleration);

}  // namespace sph::engine
