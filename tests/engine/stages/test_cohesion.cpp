// Cohesion once per pair (engine/stages/cohesion.cpp, cohesion_once_per_pair, on the cluster list
// of engine/cluster_list.hpp): each fluid pair gives i 2k m_j ∇_i W̃_ij and j the opposite
// reaction scaled by m_i; against a hand computation on two particles, and against the full-list
// form (attraction.hpp) on a random block, where it must agree to within one fixed-point step a
// term and give the same bits however the clusters are split into ranges.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/cluster_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/stages/attraction.hpp"
#include "engine/stages/cohesion.hpp"
#include "kernels/cubic_spline.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

namespace {
template <int D>
engine::NeighbourList list_of(const std::vector<Vec<D>>& x, const std::vector<Kind>& kind, double narrow, double wide) {
  engine::CellListSearch<D> cells;
  cells.build(x, wide, kind);
  engine::NeighbourList list;
  engine::build_neighbour_list<D>(cells, x, kind, narrow, wide, list);
  return list;
}

// The once-per-pair stage over the given split of the clusters (cut points past the end are
// clamped), its sums collected per particle; non-fluid particles get zero.
template <int D>
std::vector<Vec<D>> once_per_pair(const kernels::CubicSpline<D>& W, double k, const std::vector<Kind>& kind,
                                  const std::vector<Vec<D>>& x, const std::vector<double>& m,
                                  std::vector<std::size_t> cuts, double* resolution = nullptr) {
  engine::ClusterList clusters;
  engine::build_cluster_list<D>(x, kind, std::cbrt(8.0) * 1e-4, W.support(), clusters);
  std::vector<engine::ClusterRecord<D>> records(clusters.clusters());
  engine::pack_cluster_records<D>({0, clusters.clusters()}, clusters, x, m, records);
  engine::FixedPointSum<D> sums;
  sums.reset(clusters.member.size(), engine::cohesion_sum_bound<D>(clusters, W, k, kind, m));
  for (auto& cut : cuts) cut = std::min(cut, clusters.clusters());
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
    engine::cohesion_once_per_pair<D>({cuts[c], cuts[c + 1]}, clusters, W, k, records, sums);
  std::vector<Vec<D>> a(x.size(), Vec<D>::Zero());
  engine::collect_cohesion<D>({0, clusters.clusters()}, clusters, sums, a);
  if (resolution) *resolution = sums.resolution();
  return a;
}
}  // namespace

TEST_CASE("cohesion once per pair: two particles attract with 2k m dW~/dr, equal and opposite") {
  const double h_tension = 3.6e-4, k = 2.5, m0 = 1e-9, m1 = 3e-9;
  const kernels::CubicSpline<3> W(h_tension);
  const std::vector<Vec<3>> x{{0, 0, 0}, {0.5 * h_tension, 0, 0}};
  const std::vector<Kind> kind(2, Kind::Fluid);
  const std::vector<double> m{m0, m1};
  const auto a = once_per_pair<3>(W, k, kind, x, m, {0, 1});
  // ∇_0 W̃_01 = dW̃/dr (x_0 − x_1)/r = −dW̃/dr e_x, with dW̃/dr < 0: particle 0 is pulled towards 1.
  const double dW = W.dW(0.5 * h_tension);
  REQUIRE(dW < 0.0);
  CHECK(a[0][0] == doctest::Approx(-2.0 * k * m1 * dW).epsilon(1e-12));
  CHECK(a[1][0] == doctest::Approx(2.0 * k * m0 * dW).epsilon(1e-12));
  CHECK(a[0][1] == 0.0);
  CHECK(m0 * a[0][0] + m1 * a[1][0] == doctest::Approx(0.0).scale(m1 * std::abs(a[0][0])).epsilon(1e-12));
}

TEST_CASE("cohesion once per pair: the full-list result to a fixed-point step a term, the same bits however split") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dx = 1e-4, h_tension = 3.6e-4, k = 0.8;
  const kernels::CubicSpline<3> W(h_tension);
  std::vector<Vec<3>> x;
  std::vector<Kind> kind;
  std::vector<double> m;
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b)
      for (int c = 0; c < 10; ++c) {
        x.emplace_back((a + 0.3 * u(rng)) * dx, (b + 0.3 * u(rng)) * dx, (c + 0.3 * u(rng)) * dx);
        kind.push_back(c < 2 ? Kind::Wall : (x.size() % 53 == 0 ? Kind::Removed : Kind::Fluid));
        m.push_back(1e-9 * (0.8 + 0.4 * u(rng)));
      }
  const std::size_t n = x.size();
  const auto list = list_of<3>(x, kind, 2e-4, W.support());
  std::vector<Vec<3>> full(n);
  engine::attraction<3>({0, n}, list, engine::Segment::FluidWide, W, k, kind, x, m, full);

  double resolution = 0.0;
  const auto whole = once_per_pair<3>(W, k, kind, x, m, {0, n}, &resolution);
  const auto split = once_per_pair<3>(W, k, kind, x, m, {0, 1, 13, 14, 50, 77, n});
  std::size_t differing = 0, fluid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    differing += whole[i] != split[i];
    if (kind[i] != Kind::Fluid) {
      CHECK(whole[i] == Vec<3>::Zero());
      continue;
    }
    ++fluid;
    // Each of i's terms is rounded once (half a step), and the full list's double sum is far
    // more accurate than that: one step per partner bounds the difference.
    const double allowed = static_cast<double>(list.of(i, engine::Segment::FluidWide).size()) * resolution;
    for (int d = 0; d < 3; ++d) CHECK(std::abs(whole[i][d] - full[i][d]) <= allowed);
  }
  CHECK(differing == 0);
  CHECK(fluid > 700);
  // The resolution is small against the accelerations themselves.
  double largest = 0.0;
  for (const auto& a : full) largest = std::max(largest, a.norm());
  CHECK(resolution < 1e-12 * largest);
}
