#include "density_gradient.hpp"

#include <Eigen/Dense>
#include <array>
#include <tuple>
#include <utility>

#include "engine/pair_loop.hpp"
#include "instantiate.hpp"

namespace sph::engine {

namespace {
// |det L| below this share of (tr L / D)^D: L is too close to singular to invert.
constexpr double singular_share = 1e-3;

// The entries (row, column) of L's lower triangle, column by column: L is symmetric, so the pair
// loop sums these D(D+1)/2 and not all D².
template <int D>
constexpr auto lower_triangle() {
  std::array<std::pair<int, int>, D*(D + 1) / 2> entries{};
  std::size_t k = 0;
  for (int column = 0; column < D; ++column)
    for (int row = column; row < D; ++row) entries[k++] = {row, column};
  return entries;
}

// x = L⁻¹ g for a symmetric D×D matrix L through its adjugate (Cramer's rule), or zero where L is
// too close to singular: a few products where Eigen's LDLT and std::pow took a fifth of the
// stage's time in 2D (perf/RESULTS.md). Past the determinant test the adjugate is as accurate as
// the factorisation. Written out in scalars: Eigen's products use FMA where the target has it,
// which would make a native build's bits differ from a portable one's.
template <int D>
Vec<D> solve_symmetric(const Eigen::Matrix<double, D, D>& L, const Vec<D>& g) {
  const double scale = L.trace() / D;
  Vec<D> x;
  double determinant;
  if constexpr (D == 2) {
    determinant = L(0, 0) * L(1, 1) - L(0, 1) * L(0, 1);
    x << L(1, 1) * g[0] - L(0, 1) * g[1], L(0, 0) * g[1] - L(0, 1) * g[0];
  } else {
    const double c00 = L(1, 1) * L(2, 2) - L(1, 2) * L(1, 2), c01 = L(0, 2) * L(1, 2) - L(0, 1) * L(2, 2),
                 c02 = L(0, 1) * L(1, 2) - L(0, 2) * L(1, 1), c11 = L(0, 0) * L(2, 2) - L(0, 2) * L(0, 2),
                 c12 = L(0, 1) * L(0, 2) - L(0, 0) * L(1, 2), c22 = L(0, 0) * L(1, 1) - L(0, 1) * L(0, 1);
    determinant = L(0, 0) * c00 + L(0, 1) * c01 + L(0, 2) * c02;
    x << c00 * g[0] + c01 * g[1] + c02 * g[2], c01 * g[0] + c11 * g[1] + c12 * g[2],
        c02 * g[0] + c12 * g[1] + c22 * g[2];
  }
  const double scale_d = D == 2 ? scale * scale : scale * scale * scale;
  if (!(scale > 0.0) || determinant < singular_share * scale_d) return Vec<D>::Zero();
  for (int d = 0; d < D; ++d) x[d] /= determinant;
  return x;
}
}  // namespace

template <int D, class Kernel>
void density_gradient(IndexRange range, const NeighbourList& list, const Kernel& W, std::span<const Kind> kind,
                      std::span<const PairState> state, std::span<Vec<D>> gradient) {
  static constexpr auto lower = lower_triangle<D>();
  using Entries = std::make_index_sequence<lower.size()>;
  using F = PairStateField<D>;
  // x, V and the diffused density: the record's leading fields.
  gather_pairs<D, 2, F::diffused_density + 1>(
      range, list, Segment::FluidNear, W.support(), state, [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) {
        const Batch weight = p.volume_j * gradient_factor(W, p);  // V_j F
        // Σ V_j (ρ_j − ρ_i) F x_ij (of the density δ-SPH diffuses), and the lower triangle of −Σ V_j F x_ij x_ijᵀ.
        return [&]<std::size_t... k>(std::index_sequence<k...>) {
          return std::tuple{(weight * (p.diffused_density_j - state[p.i][F::diffused_density])) * p.xij,
                            ((-weight * p.xij[lower[k].second]) * p.xij[lower[k].first])...};
        }(Entries{});
      },
      [&](std::size_t i, const auto& sums) {
        gradient[i] = Vec<D>::Zero();
        if (kind[i] != Kind::Fluid) return;
        Eigen::Matrix<double, D, D> L;
        [&]<std::size_t... k>(std::index_sequence<k...>) {
          ((L(lower[k].first, lower[k].second) = L(lower[k].second, lower[k].first) = std::get<k + 1>(sums)), ...);
        }(Entries{});
        gradient[i] = solve_symmetric<D>(L, std::get<0>(sums));
      });
}

#define SPH_INSTANTIATE(D, K)                                                                                  \
  template void density_gradient<D, K>(IndexRange, const NeighbourList&, const K&, std::span<const Kind>,      \
                                       std::span<const PairState>, std::span<Vec<D>>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
