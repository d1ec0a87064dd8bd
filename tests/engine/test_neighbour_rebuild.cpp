// The rebuild's reuse test (engine/neighbour_rebuild.hpp): the list is kept while no particle has
// moved skin/2 since the build, and a kept list still holds every pair within the support.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>

#include "engine/neighbour_rebuild.hpp"

using namespace sph::engine;

namespace {
template <int D>
Particles<D> lattice(int side, double dx) {
  Particles<D> p;
  const int n = D == 2 ? side * side : side * side * side;
  for (int c = 0; c < n; ++c) {
    Vec<D> x;
    int rest = c;
    for (int d = 0; d < D; ++d) x[d] = dx * (rest % side), rest /= side;
    p.add(Kind::Fluid, 1.0, x, Vec<D>::Zero(), 1.0);
  }
  return p;
}
// Where a particle of creation index `id` sits now (the rebuild reorders them).
template <int D>
std::size_t where_is(const Particles<D>& p, std::uint32_t id) {
  return static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), id) - p.id.begin());
}
}  // namespace

TEST_CASE_TEMPLATE("the list is kept while no particle has moved half the skin", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const double dx = 1.0, skin = 0.3;
  NeighbourRebuild<D> rebuild({2.0, 3.6, skin, SearchKind::CellList});
  Particles<D> p = lattice<D>(10, dx);
  NeighbourList list;
  REQUIRE(rebuild.update(p, list, false));  // never built

  // Two particles 0.45 of the skin each: 0.9 of the skin together, so no pair can have closed in
  // by the skin.
  p.position[where_is(p, 11)][0] += 0.45 * skin;
  p.position[where_is(p, 57)][1] -= 0.45 * skin;
  CHECK_FALSE(rebuild.update(p, list, false));
  // One of them on to 0.55: rebuilt.
  p.position[where_is(p, 57)][1] -= 0.1 * skin;
  CHECK(rebuild.update(p, list, false));
  CHECK(rebuild.rebuilds() == 2);
  // Measured from the new build: nothing has moved since.
  CHECK_FALSE(rebuild.update(p, list, false));
  // A forced rebuild rebuilds all the same.
  CHECK(rebuild.update(p, list, true));
}

TEST_CASE_TEMPLATE("a kept list holds every pair within the support", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const double dx = 1.0, narrow = 2.0, wide = 3.6, skin = 0.3;
  NeighbourRebuild<D> rebuild({narrow, wide, skin, SearchKind::CellList});
  Particles<D> p = lattice<D>(D == 2 ? 16 : 9, dx);
  NeighbourList list;
  rebuild.update(p, list, false);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> step(0.0, 0.005 * dx);
  std::size_t kept = 0, missing = 0;
  for (int n = 0; n < 60; ++n) {
    // Random walks, and a pair of particles driven head-on at each other (the worst case).
    for (auto& x : p.position)
      for (int d = 0; d < D; ++d) x[d] += step(rng);
    p.position[where_is(p, 20)][0] += 0.01 * dx, p.position[where_is(p, 24)][0] -= 0.01 * dx;
    kept += !rebuild.update(p, list, false);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto near = list.of(i, Segment::FluidNear), far = list.of(i, Segment::FluidWide);
      const std::set<std::uint32_t> near_set(near.begin(), near.end()), wide_set(far.begin(), far.end());
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const double r = (p.position[i] - p.position[j]).norm();
        missing += r < narrow && !near_set.contains(static_cast<std::uint32_t>(j));
        missing += r < wide && !wide_set.contains(static_cast<std::uint32_t>(j));
      }
    }
  }
  CHECK(missing == 0);
  CHECK(kept > 30);  // the test exercises reuse, not rebuilds alone
}
