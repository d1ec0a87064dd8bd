#include "particle_shift.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

namespace {
constexpr double clumping_weight = 0.2;  // R, Sun et al. (2017)
}  // namespace

template <int D, class Kernel>
void particle_shift(IndexRange range, const NeighbourList& list, const Kernel& W, const ParticleShift& shift, double dt,
                    std::span<const Kind> kind, std::span<const Vec<D>> position, std::span<const Vec<D>> velocity,
                    std::span<const double> mass, std::span<const double> density,
                    std::span<const double> nearest_fluid_partner, std::span<Vec<D>> displacement) {
  const auto shifted = [&](std::size_t i) {
    return kind[i] == Kind::Fluid && (shift.gate <= 0.0 || nearest_fluid_partner[i] < shift.gate);
  };
  // The sums: C_i = Σ_j V_j W_ij (less i's own term), ∇C_i = Σ_j V_j ∇_i W_ij and the
  // anti-clumping gradient Σ_j [1 + R f⁴] V_j ∇_i W_ij.
  gather_pairs<D>(
      range, list, Segment::Near, W.support(), position, shifted,
      [&](const Pairs<D>& p) {
        const Batch w = W.W(p.r), volume = p.gather(mass) / p.gather(density);
        const Batch f = w / shift.reference_W, f2 = f * f;
        const BatchVec<D> grad = (volume * gradient_factor(W, p)) * p.xij;
        return std::tuple{volume * w, grad, (1.0 + clumping_weight * f2 * f2) * grad};
      },
      [&](std::size_t i, const std::tuple<double, Vec<D>, Vec<D>>& sums) {
        displacement[i] = Vec<D>::Zero();
        if (!shifted(i)) return;
        const auto& [neighbour_concentration, gradient, anti_clumping] = sums;
        const double concentration = neighbour_concentration + mass[i] / density[i] * W.W(0.0);
        if (concentration < shift.isolated) return;
        Vec<D> d = -(shift.coefficient * W.h * velocity[i].norm() * dt) * anti_clumping;
        if (concentration < shift.interior && gradient.squaredNorm() > 0) {
          const Vec<D> n = gradient.normalized();
          d -= d.dot(n) * n;
        }
        const double length = d.norm();
        if (length > shift.max_shift) d *= shift.max_shift / length;
        displacement[i] = d;
      });
}

template <int D>
void apply_shift(IndexRange range, std::span<const Kind> kind, std::span<const Vec<D>> displacement,
                 std::span<Vec<D>> position) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid) position[i] += displacement[i];
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void particle_shift<D, K>(IndexRange, const NeighbourList&, const K&, const ParticleShift&, double, \
                                     std::span<const Kind>, std::span<const Vec<D>>, std::span<const Vec<D>>, \
                                     std::span<const double>, std::span<const double>, std::span<const double>, \
                                     std::span<Vec<D>>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)
template void apply_shift<2>(IndexRange, std::span<const Kind>, std::span<const Vec<2>>, std::span<Vec<2>>);
template void apply_shift<3>(IndexRange, std::span<const Kind>, std::span<const Vec<3>>, std::span<Vec<3>>);

}  // namespace sph::engine
