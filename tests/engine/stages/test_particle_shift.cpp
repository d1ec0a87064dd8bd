// Particle shifting with a pair gate (engine/stages/particle_shift.cpp): with `gate` > 0 only
// particles with a fluid partner closer than the gate move, and a pair moves apart; without it
// the shift also moves the particles around the pair.
#include <doctest/doctest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/stages/particle_shift.hpp"
#include "kernels/quintic_mod.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

TEST_CASE("particle shift: with a pair gate only the paired particles move, and apart") {
  const double dx = 1e-4, h = 2 * dx, rho = 1000.0, m = rho * dx * dx;
  const kernels::QuinticMod<2> W(h);
  std::vector<Vec<2>> x;
  for (int a = 0; a < 13; ++a)
    for (int b = 0; b < 13; ++b) x.emplace_back(a * dx, b * dx);
  const std::size_t first = 6 * 13 + 6, second = first + 13;  // the centre and its +x neighbour
  x[second][0] = x[first][0] + 0.3 * dx;  // a pair 0.3 dx apart
  const std::size_t n = x.size();
  const std::vector<Kind> kind(n, Kind::Fluid);
  const std::vector<Vec<2>> v(n, Vec<2>(1.0, 0.0));
  const std::vector<double> mass(n, m), density(n, rho);
  engine::CellListSearch<2> cells;
  cells.build(x, W.support(), kind);
  engine::NeighbourList list;
  engine::build_neighbour_list<2>(cells, x, kind, W.support(), 0.0, list);

  // Each particle's nearest fluid partner, as the fluid-force stage reports it.
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && (x[i] - x[j]).norm() < W.support()) nearest[i] = std::min(nearest[i], (x[i] - x[j]).norm());
  const auto shifted = [&](double gate) {
    const engine::ParticleShift shift{6.0, W.W(dx), 0.1 * dx, gate};
    std::vector<Vec<2>> d(n);
    engine::particle_shift<2>(engine::IndexRange{0, n}, list, W, shift, 1e-6, kind, x, v, mass, density, nearest, d);
    return d;
  };
  const auto gated = shifted(0.7 * dx), all = shifted(0.0);
  std::size_t moved_gated = 0, moved_all = 0;
  for (std::size_t i = 0; i < n; ++i) {
    moved_gated += gated[i].norm() > 0.0;
    moved_all += all[i].norm() > 0.0 && i != first && i != second;
  }
  CHECK(moved_gated == 2);
  CHECK(gated[first].norm() > 0.0);
  CHECK(gated[second].norm() > 0.0);
  CHECK((gated[second] - gated[first]).dot(x[second] - x[first]) > 0.0);  // the pair opens
  CHECK(moved_all > 2);  // without the gate the neighbours of the pair move too
}
