// The CSR neighbour list groups each row as [wall near][fluid near][fluid wide-only]
// (engine/neighbour_list.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>

#include "engine/cell_list.hpp"
#include "engine/kdtree_search.hpp"
#include "engine/neighbour_list.hpp"

using namespace sph::engine;

TEST_CASE_TEMPLATE("neighbour list segments hold exactly the pairs each stage needs", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 1500;
  std::vector<Vec<D>> x(n);
  std::vector<Kind> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = u(rng);
    kind[i] = x[i][D - 1] < 0.2 ? Kind::Wall : (i % 97 == 0 ? Kind::Removed : Kind::Fluid);
  }
  const double narrow = 0.06, wide = 0.11;
  CellListSearch<D> cells;
  cells.build(x, wide, kind);
  NeighbourList list;
  build_neighbour_list<D>(cells, x, kind, narrow, wide, list);
  KdTreeSearch<D> tree;
  tree.build(x, wide, kind);
  NeighbourList list_tree;
  build_neighbour_list<D>(tree, x, kind, narrow, wide, list_tree);

  auto as_set = [](std::span<const std::uint32_t> s) { return std::set<std::uint32_t>(s.begin(), s.end()); };
  std::size_t errors = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::uint32_t> wall_near, fluid_near, fluid_wide;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || kind[i] == Kind::Removed || kind[j] == Kind::Removed) continue;
      const double r = (x[i] - x[j]).norm();
      if (kind[i] == Kind::Fluid && kind[j] == Kind::Wall && r < narrow) wall_near.insert(j);
      if (kind[j] == Kind::Fluid && r < narrow) fluid_near.insert(j);
      if (kind[i] == Kind::Fluid && kind[j] == Kind::Fluid && r < wide) fluid_wide.insert(j);
    }
    for (const NeighbourList* l : {&list, &list_tree}) {
      errors += as_set(l->of(i, Segment::WallNear)) != wall_near;
      errors += as_set(l->of(i, Segment::FluidNear)) != fluid_near;
      if (kind[i] == Kind::Fluid) errors += as_set(l->of(i, Segment::FluidWide)) != fluid_wide;
      if (kind[i] == Kind::Wall) errors += !l->of(i, Segment::WallNear).empty();
      errors += l->of(i, Segment::Near).size() != wall_near.size() + fluid_near.size();
    }
  }
  CHECK(errors == 0);
  // Deterministic: a second build gives the same list entry for entry.
  NeighbourList again;
  build_neighbour_list<D>(cells, x, kind, narrow, wide, again);
  CHECK(again.index == list.index);
}

TEST_CASE("neighbour list without a wide radius has no wide-only entries") {
  std::vector<Vec<2>> x{{0, 0}, {0.05, 0}, {0.09, 0}};
  std::vector<Kind> kind(3, Kind::Fluid);
  CellListSearch<2> cells;
  cells.build(x, 0.06, kind);
  NeighbourList list;
  build_neighbour_list<2>(cells, x, kind, 0.06, 0.0, list);
  CHECK(list.of(0, Segment::FluidNear).size() == 1);
  CHECK(list.of(1, Segment::FluidNear).size() == 2);
  CHECK(list.of(0, Segment::FluidWide).size() == 1);
}
