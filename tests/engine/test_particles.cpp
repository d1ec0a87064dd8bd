// Structure-of-arrays storage and the spatial sort (engine/particles.cpp, engine/cell_grid.cpp).
#include <doctest/doctest.h>

#include <random>

#include "engine/cell_grid.hpp"
#include "engine/particles.hpp"

using namespace sph::engine;

TEST_CASE("one permutation reorders every field together") {
  Particles<3> p;
  for (int i = 0; i < 5; ++i)
    p.add(i % 2 ? Kind::Wall : Kind::Fluid, 1.0 + i, Vec<3>::Constant(i), Vec<3>::Constant(-i), 1000.0 + i);
  for (std::size_t i = 0; i < 5; ++i) p.pressure[i] = 10.0 * i, p.tension_density[i] = 20.0 * i;
  const std::vector<std::uint32_t> order{4, 2, 0, 3, 1};
  p.permute(order);
  for (std::size_t n = 0; n < 5; ++n) {
    const double i = order[n];
    CHECK(p.id[n] == order[n]);
    CHECK(p.mass[n] == 1.0 + i);
    CHECK(p.position[n][2] == i);
    CHECK(p.velocity[n][0] == -i);
    CHECK(p.velocity_previous[n][1] == -i);
    CHECK(p.density[n] == 1000.0 + i);
    CHECK(p.density_previous[n] == 1000.0 + i);
    CHECK(p.pressure[n] == 10.0 * i);
    CHECK(p.tension_density[n] == 20.0 * i);
    CHECK(p.kind[n] == (order[n] % 2 ? Kind::Wall : Kind::Fluid));
  }
  CHECK(p.count(Kind::Wall) == 2);
  CHECK_THROWS(p.permute(std::vector<std::uint32_t>{0, 1}));
}

TEST_CASE("spatial order groups particles by cell along the Morton curve") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<2>> x(2000);
  std::vector<std::uint32_t> id(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = {u(rng), u(rng)}, id[i] = static_cast<std::uint32_t>(i);
  const CellGrid<2> grid(Vec<2>::Zero(), Vec<2>::Ones(), 0.1);
  CHECK(grid.dims() == std::array<int, 2>{10, 10});
  const auto order = spatial_order<2>(grid, x, id);
  std::vector<bool> seen(x.size(), false);
  std::uint64_t previous = 0;
  for (std::size_t n = 0; n < order.size(); ++n) {
    CHECK_FALSE(seen[order[n]]);
    seen[order[n]] = true;
    const auto key = CellGrid<2>::morton(grid.cell_of(x[order[n]]));
    CHECK(key >= previous);  // non-decreasing key: each cell's particles are contiguous
    previous = key;
  }
  // Morton interleaving: cell (x=1, y=0) -> 1, (0, 1) -> 2, (1, 1) -> 3, (2, 0) -> 4.
  CHECK(CellGrid<2>::morton({1, 0}) == 1);
  CHECK(CellGrid<2>::morton({0, 1}) == 2);
  CHECK(CellGrid<2>::morton({1, 1}) == 3);
  CHECK(CellGrid<2>::morton({2, 0}) == 4);
  CHECK(CellGrid<3>::morton({0, 0, 1}) == 4);
  // Points outside the box are clamped into the boundary cells.
  CHECK(grid.cell_of(Vec<2>{-5.0, 7.0}) == std::array<int, 2>{0, 9});
}
