#include "cohesion.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "engine/cluster_loop.hpp"
#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"

namespace sph::engine {

namespace {
// a_i = −Σ_j m_j (s_i + s_j) ∇_i W̃_ij for per-particle stresses s = p̃/ρ̃² (+ min(p, 0)/ρ²).
template <int D, class Stress>
void stress_through_tension_kernel(IndexRange range, const NeighbourList& list,
                                   const kernels::CubicSpline<D>& W_tension, std::span<const Kind> kind,
                                   std::span<const Vec<D>> position, std::span<const double> mass,
                                   Stress&& stress, std::span<Vec<D>> acceleration) {
  gather_pairs<D>(
      range, list, Segment::FluidWide, W_tension.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) {
        const Batch stress_j([&](auto lane) { return stress(p.j[lane]); });
        return pressure_term(p.gather(mass), stress(p.i), stress_j, gradient_factor(W_tension, p)) * p.xij;
      },
      [&](std::size_t i, const Vec<D>& a) { acceleration[i] = a; });
}
}  // namespace

template <int D>
void cohesion(IndexRange range, const NeighbourList& list, const kernels::CubicSpline<D>& W_tension,
              double k, std::span<const Kind> kind, std::span<const Vec<D>> position,
              std::span<const double> mass, std::span<const double> tension_over_density2,
              std::span<Vec<D>> acceleration) {
  if (tension_over_density2.size() != kind.size())
    throw std::invalid_argument("cohesion: the routed Tait tension needs one value per particle");
  stress_through_tension_kernel<D>(range, list, W_tension, kind, position, mass,
                                   [&](std::size_t n) { return -k + tension_over_density2[n]; }, acceleration);
}

template <int D>
void cohesion_once_per_pair(IndexRange clusters, const ClusterList& list, const kernels::CubicSpline<D>& W_tension,
                            double k, std::span<const ClusterRecord<D>> records, FixedPointSum<D>& sums) {
  exchange_cluster_pairs<D>(
      clusters, list, records, W_tension.support(),
      [&](const ClusterPairs<D>& p) {
        const Batch F = gradient_factor(W_tension, p);
        return std::pair{cohesion_term(p.mass_j, k, F) * p.xij, cohesion_term(Batch(-p.mass_i), k, F) * p.xij};
      },
      sums);
}

template <int D>
double cohesion_sum_bound(const ClusterList& list, const kernels::CubicSpline<D>& W_tension, double k,
                          std::span<const Kind> kind, std::span<const double> mass) {
  double heaviest = 0.0;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == Kind::Fluid) heaviest = std::max(heaviest, mass[i]);
  // Zero without fluid: FixedPointSum raises a zero bound to one that keeps its scale finite.
  return 2.0 * k * heaviest * W_tension.max_abs_dW() * static_cast<double>(std::max<std::size_t>(list.most_pairs, 1));
}

template <int D>
void collect_cohesion(IndexRange clusters, const ClusterList& list, const FixedPointSum<D>& sums,
                      std::span<Vec<D>> acceleration) {
  for (std::size_t c = clusters.begin; c < clusters.end; ++c)
    for (std::size_t l = 0; l < list.count[c]; ++l) {
      const std::size_t slot = c * ClusterList::width + l;
      acceleration[list.member[slot]] = sums.total(slot);
    }
}

template <int D>
void cohesion_from_tension_density(IndexRange range, const NeighbourList& list,
                                   const kernels::CubicSpline<D>& W_tension, double k,
                                   std::span<const Kind> kind, std::span<const Vec<D>> position,
                                   std::span<const double> mass,
                                   std::span<const double> tension_density,
                                   std::span<const double> tension_over_density2,
                                   std::span<Vec<D>> acceleration) {
  auto stress = [&](std::size_t n) {  // p̃/ρ̃² with p̃ = −k ρ̃² (eq. 5)
    const double rho = tension_density[n];
    return (-k * rho * rho) / (rho * rho) + (tension_over_density2.empty() ? 0.0 : tension_over_density2[n]);
  };
  stress_through_tension_kernel<D>(range, list, W_tension, kind, position, mass, stress, acceleration);
}

#define SPH_INSTANTIATE(D)                                                                       \
  template void cohesion<D>(IndexRange, const NeighbourList&, const kernels::CubicSpline<D>&,    \
                            double, std::span<const Kind>, std::span<const Vec<D>>,             \
                            std::span<const double>, std::span<const double>, std::span<Vec<D>>); \
  template void cohesion_from_tension_density<D>(                                                \
      IndexRange, const NeighbourList&, const kernels::CubicSpline<D>&, double,                  \
      std::span<const Kind>, std::span<const Vec<D>>, std::span<const double>,                   \
      std::span<const double>, std::span<const double>, std::span<Vec<D>>);                     \
  template void cohesion_once_per_pair<D>(IndexRange, const ClusterList&, const kernels::CubicSpline<D>&, double, \
                                          std::span<const ClusterRecord<D>>, FixedPointSum<D>&);          \
  template double cohesion_sum_bound<D>(const ClusterList&, const kernels::CubicSpline<D>&, double,        \
                                        std::span<const Kind>, std::span<const double>);                   \
  template void collect_cohesion<D>(IndexRange, const ClusterList&, const FixedPointSum<D>&, std::span<Vec<D>>);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)

}  // namespace sph::engine
