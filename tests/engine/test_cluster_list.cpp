// The cluster pair list (engine/cluster_list.cpp): every fluid particle in exactly one cluster of
// at most 8, walls and removed particles in none; every fluid pair within the radius covered by
// one listed cluster pair ci ≤ cj; clusters of a lattice compact (about 2 × 2 × 2 spacings, the
// layout's aim); the same list whatever the thread count; and the lists of two radii from one
// search are those of two searches.
#include <doctest/doctest.h>
#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "engine/cluster_list.hpp"

using namespace sph::engine;

namespace {
template <int D>
std::pair<std::vector<Vec<D>>, std::vector<Kind>> random_block(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<D>> x(n);
  std::vector<Kind> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = u(rng);
    kind[i] = x[i][D - 1] < 0.2 ? Kind::Wall : (i % 97 == 0 ? Kind::Removed : Kind::Fluid);
  }
  return {x, kind};
}
}  // namespace

TEST_CASE_TEMPLATE("cluster list: each fluid particle once, every pair within the radius covered", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const std::size_t n = 1500;
  const auto [x, kind] = random_block<D>(n, 5);
  const double spacing = std::pow(1.0 / static_cast<double>(n), 1.0 / D), radius = 0.11;
  ClusterList list;
  build_cluster_list<D>(x, kind, std::pow(8.0, 1.0 / D) * spacing, radius, list);

  std::vector<std::size_t> cluster_of(n, list.clusters()), seen(n, 0);
  for (std::size_t c = 0; c < list.clusters(); ++c) {
    REQUIRE(list.count[c] >= 1);
    REQUIRE(list.count[c] <= ClusterList::width);
    for (std::size_t l = 0; l < ClusterList::width; ++l) {
      const std::uint32_t p = list.member[c * ClusterList::width + l];
      if (l < list.count[c]) ++seen[p], cluster_of[p] = c;
      else CHECK(p == list.member[c * ClusterList::width]);  // padding repeats the first member
    }
    const auto partners = list.partners(c);
    REQUIRE(!partners.empty());
    CHECK(partners.front() == c);  // a cluster's own pairs first
    CHECK(std::is_sorted(partners.begin(), partners.end()));
  }
  std::size_t misplaced = 0, missing = 0, pairs = 0;
  for (std::size_t i = 0; i < n; ++i) misplaced += seen[i] != (kind[i] == Kind::Fluid ? 1u : 0u);
  CHECK(misplaced == 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (kind[i] != Kind::Fluid || kind[j] != Kind::Fluid || (x[i] - x[j]).squaredNorm() >= radius * radius) continue;
      ++pairs;
      const auto [a, b] = std::minmax(cluster_of[i], cluster_of[j]);
      const auto partners = list.partners(a);
      missing += !std::binary_search(partners.begin(), partners.end(), static_cast<std::uint32_t>(b));
    }
  CHECK(missing == 0);
  CHECK(pairs > 1000 * D);
  // The most pairs a particle is in bounds the pairs each particle actually has.
  std::vector<std::size_t> partners_of(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      partners_of[i] += j != i && kind[i] == Kind::Fluid && kind[j] == Kind::Fluid && (x[i] - x[j]).squaredNorm() < radius * radius;
  CHECK(*std::max_element(partners_of.begin(), partners_of.end()) <= list.most_pairs);
}

TEST_CASE("cluster list: a lattice's clusters are full and compact, and the list is the same on 1 and 2 threads") {
  std::vector<Vec<3>> x;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int a = 0; a < 16; ++a)
    for (int b = 0; b < 16; ++b)
      for (int c = 0; c < 16; ++c) x.emplace_back(a, b, c + jitter(rng));  // columns of 2 × 2 exactly
  const std::vector<Kind> kind(x.size(), Kind::Fluid);
  auto build = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    ClusterList list;
    build_cluster_list<3>(x, kind, 2.0, 4.0, list);
    return list;
  };
  const ClusterList one = build(1), two = build(2);
  CHECK(one.member == two.member);
  CHECK(one.count == two.count);
  CHECK(one.row == two.row);
  CHECK(one.partner == two.partner);
  // 16 layers per column of 2 × 2: every cluster holds 8, as two layers of 2 × 2 (each box edge
  // one spacing, the jitter along the columns adding at most 0.1).
  CHECK(one.clusters() == x.size() / 8);
  for (std::size_t c = 0; c < one.clusters(); ++c) {
    REQUIRE(one.count[c] == 8);
    Vec<3> lo = x[one.member[c * 8]], hi = lo;
    for (std::size_t l = 1; l < 8; ++l) lo = lo.cwiseMin(x[one.member[c * 8 + l]]), hi = hi.cwiseMax(x[one.member[c * 8 + l]]);
    CHECK((hi - lo).maxCoeff() < 1.1);
  }
}

TEST_CASE_TEMPLATE("cluster lists: the lists of two radii from one search are those built one at a time", V, Vec<2>,
                   Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const auto [x, kind] = random_block<D>(1500, 11);
  const double edge = std::pow(8.0 / 1500.0, 1.0 / D);
  ClusterListWorkspace<D> workspace;
  ClusterList wide, narrow, wide_alone, narrow_alone;
  const std::array<double, 2> radii{0.2, 0.11};
  const std::array<ClusterList*, 2> lists{&wide, &narrow};
  build_cluster_lists<D>(x, kind, edge, radii, lists, workspace);
  build_cluster_list<D>(x, kind, edge, 0.2, wide_alone);
  build_cluster_list<D>(x, kind, edge, 0.11, narrow_alone);
  CHECK(5 * narrow.partner.size() < 4 * wide.partner.size());  // the radius does select (1.5–1.9× fewer here)
  for (const auto& [list, alone] : {std::pair{&wide, &wide_alone}, std::pair{&narrow, &narrow_alone}}) {
    CHECK(list->member == alone->member);
    CHECK(list->count == alone->count);
    CHECK(list->row == alone->row);
    CHECK(list->partner == alone->partner);
    CHECK(list->most_pairs == alone->most_pairs);
  }
  const std::array<double, 2> wrong_order{0.11, 0.2};
  CHECK_THROWS_AS(build_cluster_lists<D>(x, kind, edge, wrong_order, lists, workspace), std::invalid_argument);
}
