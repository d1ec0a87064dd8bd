#include "wall_forces.hpp"

#include <algorithm>

#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void wall_forces(IndexRange range, const NeighbourList& list, const Kernel& W,
                 const WallFriction& friction, std::span<const Kind> kind, std::span<const PairState> state,
                 std::span<const Vec<D>> velocity, std::span<Vec<D>> acceleration,
                 std::span<double> drag_rate, std::span<Vec<D>> drag_normal) {
  // The sums: the pressure (and artificial viscosity) acceleration, the drag rate λ_i (1/s) and
  // Σ_wall V_j ∇_i W_ij, which points into the wall. One batch at a time: a wall row is a batch or
  // two, and two frames live across this term's branches spill (the 2D impact's stage +45%).
  gather_pairs<D, 1>(
      range, list, Segment::WallNear, W.support(), state,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) {
        const std::size_t i = p.i;
        const double density_i = state[i][PairStateField<D>::density];
        const Batch F = gradient_factor(W, p), mass_j = p.mass_j, density_j = p.density_j;
        const Batch push_only_j = kernels::positive_part(p.pressure_over_density2_j);
        BatchVec<D> pressure_acceleration =
            pressure_term(mass_j, std::max(state[i][PairStateField<D>::pressure_over_density2], 0.0), push_only_j, F) * p.xij;
        if (friction.alpha > 0)
          pressure_acceleration += artificial_viscosity_term(mass_j, friction.alpha, friction.c0, friction.h,
                                                             BatchVec<D>(velocity[i]).dot(p.xij), p.r2, density_i,
                                                             density_j, friction.eta2, F) * p.xij;
        const Batch drag_rate =
            -morris_viscosity_term(mass_j, friction.nu_wall, F, p.r2, density_i, density_j, friction.eta2);
        const BatchVec<D> into_wall = friction.tangential ? (p.volume_j * F) * p.xij : BatchVec<D>();
        return std::tuple{pressure_acceleration, drag_rate, into_wall};
      },
      [&](std::size_t i, const std::tuple<Vec<D>, double, Vec<D>>& sums) {
        const auto& [pressure_acceleration, drag, into_wall] = sums;
        Vec<D> dragged = velocity[i];
        if (friction.tangential) {
          const double norm = into_wall.norm();
          const Vec<D> n = norm > 0 ? Vec<D>(-into_wall / norm) : Vec<D>(Vec<D>::Zero());
          drag_normal[i] = n;
          dragged -= dragged.dot(n) * n;
        }
        if (friction.drag == WallDrag::Explicit) {
          acceleration[i] = pressure_acceleration - drag * dragged;
          drag_rate[i] = 0.0;
        } else {
          acceleration[i] = pressure_acceleration;
          drag_rate[i] = drag;
        }
      });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void wall_forces<D, K>(IndexRange, const NeighbourList&, const K&, const WallFriction&,      \
                                  std::span<const Kind>, std::span<const PairState>, std::span<const Vec<D>>, \
                                  std::span<Vec<D>>, std::span<double>, std::span<Vec<D>>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
