#include "wall_forces.hpp"

#include <algorithm>

#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"
#include "instantiate.hpp"

namespace sph::engine {

namespace {
template <int D>
struct WallSum {
  Vec<D> pressure_acceleration = Vec<D>::Zero();
  double drag_rate = 0.0;  // λ_i, 1/s
  Vec<D> into_wall = Vec<D>::Zero();  // Σ_wall V_j ∇_i W_ij, towards the wall
};
}  // namespace

template <int D, class Kernel>
void wall_forces(IndexRange range, const NeighbourList& list, const Kernel& W,
                 const WallFriction& friction, std::span<const Kind> kind,
                 std::span<const Vec<D>> position, std::span<const Vec<D>> velocity,
                 std::span<const double> mass, std::span<const double> density,
                 std::span<const double> pressure_over_density2, std::span<Vec<D>> acceleration,
                 std::span<double> drag_rate, std::span<Vec<D>> drag_normal) {
  auto push_only = [&](std::size_t k) { return std::max(pressure_over_density2[k], 0.0); };
  gather_pairs<WallSum<D>, D>(
      range, list, Segment::WallNear, W.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](WallSum<D>& s, std::size_t i, std::uint32_t j, const Vec<D>& xij, double r2) {
        const double F = gradient_factor(W, r2);
        s.pressure_acceleration += pressure_term(mass[j], push_only(i), push_only(j), F) * xij;
        if (friction.alpha > 0)
          s.pressure_acceleration += artificial_viscosity_term(mass[j], friction.alpha, friction.c0, friction.h,
                                                               velocity[i].dot(xij), r2, density[i], density[j],
                                                               friction.eta2, F) * xij;
        s.drag_rate -= morris_viscosity_term(mass[j], friction.nu_wall, F, r2, density[i],
                                             density[j], friction.eta2);
        if (friction.tangential) s.into_wall += (mass[j] / density[j] * F) * xij;
      },
      [&](std::size_t i, const WallSum<D>& s) {
        Vec<D> dragged = velocity[i];
        if (friction.tangential) {
          const double norm = s.into_wall.norm();
          const Vec<D> n = norm > 0 ? Vec<D>(-s.into_wall / norm) : Vec<D>(Vec<D>::Zero());
          drag_normal[i] = n;
          dragged -= dragged.dot(n) * n;
        }
        if (friction.drag == WallDrag::Explicit) {
          acceleration[i] = s.pressure_acceleration - s.drag_rate * dragged;
          drag_rate[i] = 0.0;
        } else {
          acceleration[i] = s.pressure_acceleration;
          drag_rate[i] = s.drag_rate;
        }
      });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void wall_forces<D, K>(IndexRange, const NeighbourList&, const K&,                   \
                                  const WallFriction&, std::span<const Kind>,                   \
                                  std::span<const Vec<D>>, std::span<const Vec<D>>,             \
                                  std::span<const double>, std::span<const double>,             \
                                  std::span<const double>, std::span<Vec<D>>, std::span<double>, \
                                  std::span<Vec<D>>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
