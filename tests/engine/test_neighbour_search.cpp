// The cell list and nanoflann's KD-tree must return the same neighbour sets, and both the
// brute-force N² set (engine/cell_list.cpp, engine/kdtree_search.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <initializer_list>
#include <random>
#include <stdexcept>

#include "engine/cell_list.hpp"
#include "engine/kdtree_search.hpp"

using namespace sph::engine;

namespace {
template <int D>
std::vector<std::vector<std::uint32_t>> all_neighbours(NeighbourSearch<D>& search,
                                                       const std::vector<Vec<D>>& x, double radius) {
  search.build(x, radius);
  std::vector<std::vector<std::uint32_t>> result(x.size());
  std::vector<Neighbour> found;
  for (std::size_t i = 0; i < x.size(); ++i) {
    found.clear();
    search.neighbours(i, radius, found);
    for (const auto& [j, d2] : found) {
      CHECK(d2 == (x[i] - x[j]).squaredNorm());  // the distance each search reports is exact
      result[i].push_back(j);
    }
    std::sort(result[i].begin(), result[i].end());
  }
  return result;
}

template <int D>
std::vector<std::vector<std::uint32_t>> brute_force(const std::vector<Vec<D>>& x, double radius) {
  std::vector<std::vector<std::uint32_t>> result(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (i != j && (x[i] - x[j]).squaredNorm() < radius * radius)
        result[i].push_back(static_cast<std::uint32_t>(j));
  return result;
}

template <int D>
void check_agreement(const std::vector<Vec<D>>& x, double radius) {
  CellListSearch<D> cells;
  KdTreeSearch<D> tree;
  const auto reference = brute_force<D>(x, radius);
  const auto by_cells = all_neighbours<D>(cells, x, radius);
  const auto by_tree = all_neighbours<D>(tree, x, radius);
  REQUIRE(by_cells.size() == x.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    mismatches += (by_cells[i] != reference[i]) + (by_tree[i] != reference[i]);
  CHECK(mismatches == 0);
}

template <int D>
std::vector<Vec<D>> random_cloud(std::size_t n, double extent, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, extent);
  std::vector<Vec<D>> x(n);
  for (auto& p : x)
    for (int d = 0; d < D; ++d) p[d] = u(rng);
  return x;
}

// A lattice with spacing 0.5 (exact in binary), so pairs at exactly 2 spacings sit at exactly
// radius 1.0: both searches must exclude them (the cut-off is strict).
template <int D>
std::vector<Vec<D>> lattice(int per_side) {
  std::vector<Vec<D>> x;
  std::array<int, D> n{};
  auto visit = [&](auto&& self, int d) -> void {
    if (d == D) {
      Vec<D> p;
      for (int k = 0; k < D; ++k) p[k] = 0.5 * n[k];
      x.push_back(p);
      return;
    }
    for (n[d] = 0; n[d] < per_side; ++n[d]) self(self, d + 1);
  };
  visit(visit, 0);
  return x;
}
}  // namespace

TEST_CASE_TEMPLATE("neighbour searches agree on random clouds", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  for (unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    check_agreement<D>(random_cloud<D>(D == 2 ? 3000 : 2500, 1.0, seed), 0.07);
    check_agreement<D>(random_cloud<D>(500, 1.0, seed + 10), 0.3);  // radius ≫ spacing
  }
}

TEST_CASE_TEMPLATE("neighbour searches agree on a lattice with pairs at exactly the cut-off", V,
                   Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const auto x = lattice<D>(D == 2 ? 20 : 9);
  check_agreement<D>(x, 1.0);
  // An interior node at radius 1.0 = 2 spacings keeps only those strictly inside: in 2D the 4 at
  // 0.5 and 4 at √0.5; in 3D 6 at 0.5, 12 at √0.5 and 8 at √0.75. Those at exactly 1.0 are out.
  const auto brute = brute_force<D>(x, 1.0);
  const std::size_t centre = D == 2 ? 10 * 20 + 10 : (4 * 9 + 4) * 9 + 4;
  CHECK(brute[centre].size() == (D == 2 ? 8u : 26u));
  check_agreement<D>(x, 1.0 + 1e-9);
}

TEST_CASE_TEMPLATE("neighbour searches: coincident, empty and one-point clouds", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  check_agreement<D>({}, 0.1);
  check_agreement<D>({Vec<D>::Constant(0.3)}, 0.1);
  std::vector<Vec<D>> coincident(5, Vec<D>::Constant(0.25));
  coincident.push_back(Vec<D>::Constant(0.9));
  check_agreement<D>(coincident, 0.1);
  CellListSearch<D> cells;
  const auto found = all_neighbours<D>(cells, coincident, 0.1);
  CHECK(found[0] == std::vector<std::uint32_t>{1, 2, 3, 4});
  CHECK(found[5].empty());
}

// The list builder asks for wall partners and fluid partners in two queries and relies on each
// returning its kind's points in the order a query among all returns them (so the list, and every
// sum over it, is that of one query among all): engine/neighbour_search.hpp.
TEST_CASE_TEMPLATE("neighbour searches: a query among one kind is the all-points query filtered", V, Vec<2>,
                   Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const auto x = random_cloud<D>(1500, 1.0, 5);
  std::vector<Kind> kind(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    kind[i] = x[i][D - 1] < 0.3 ? Kind::Wall : (i % 53 == 0 ? Kind::Removed : Kind::Fluid);
  CellListSearch<D> cells;
  KdTreeSearch<D> tree;
  const double radius = D == 2 ? 0.09 : 0.15;
  std::size_t checked = 0, mismatches = 0;
  for (NeighbourSearch<D>* search : std::initializer_list<NeighbourSearch<D>*>{&cells, &tree}) {
    search->build(x, radius, kind);
    std::vector<Neighbour> all, fluid, others;
    for (std::size_t i = 0; i < x.size(); ++i) {
      all.clear(), fluid.clear(), others.clear();
      search->neighbours(i, radius, all);
      search->neighbours(i, radius, fluid, Among::Fluid);
      search->neighbours(i, radius, others, Among::NotFluid);
      std::vector<std::uint32_t> expect_fluid, expect_others, got_fluid, got_others;
      for (const auto& [j, d2] : all) (kind[j] == Kind::Fluid ? expect_fluid : expect_others).push_back(j);
      for (const auto& [j, d2] : fluid) got_fluid.push_back(j);
      for (const auto& [j, d2] : others) got_others.push_back(j);
      mismatches += (got_fluid != expect_fluid) + (got_others != expect_others);
      checked += all.size();
    }
  }
  CHECK(checked > 10 * x.size());  // the cloud is dense enough to test the order
  CHECK(mismatches == 0);
  // A query among one kind needs the kinds.
  cells.build(x, radius);
  std::vector<Neighbour> found;
  CHECK_THROWS_AS(cells.neighbours(0, radius, found, Among::Fluid), std::logic_error);
}
