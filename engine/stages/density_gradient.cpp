#include "density_gradient.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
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
}  // namespace

template <int D, class Kernel>
void density_gradient(IndexRange range, const NeighbourList& list, const Kernel& W, std::span<const Kind> kind,
                      std::span<const PairState> state, std::span<Vec<D>> gradient) {
  static constexpr auto lower = lower_triangle<D>();
  using Entries = std::make_index_sequence<lower.size()>;
  gather_pairs<D>(
      range, list, Segment::FluidNear, W.support(), state, [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) {
        const Batch weight = p.volume_j * gradient_factor(W, p);  // V_j F
        // Σ V_j (ρ_j − ρ_i) F x_ij (of the density δ-SPH diffuses), and the lower triangle of −Σ V_j F x_ij x_ijᵀ.
        return [&]<std::size_t... k>(std::index_sequence<k...>) {
          return std::tuple{(weight * (p.diffused_density_j - state[p.i][D + 3])) * p.xij,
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
        const double scale = L.trace() / D;
        if (!(scale > 0.0) || L.determinant() < singular_share * std::pow(scale, D)) return;
        gradient[i] = L.ldlt().solve(std::get<0>(sums));
      });
}

#define SPH_INSTANTIATE(D, K)                                                                                  \
  template void density_gradient<D, K>(IndexRange, const NeighbourList&, const K&, std::span<const Kind>,      \
                                       std::span<const PairState>, std::span<Vec<D>>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
