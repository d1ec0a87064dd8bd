// Verlet's continuity equation (eq. 1), dρ_i/dt = Σ_j m_j v_ij · ∇_i W_ij: its fluid pairs are
// summed in the fluid-force loop and its pairs with a wall particle by add_wall_continuity
// (engine/stages/continuity.hpp, fluid_forces.hpp). Together they give the direct sum over every
// pair within the support, for fluid rows (fluid and wall partners) and wall rows (fluid partners).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/stages/continuity.hpp"
#include "engine/stages/fluid_forces.hpp"
#include "support/fluid_forces.hpp"
#include "kernels/quintic_mod.hpp"
#include "support/pair_state.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

TEST_CASE("Verlet's density rate: the force loop's fluid pairs plus the wall pairs are eq. 1's direct sum") {
  constexpr double dx = 1e-4, h = 2 * dx, skin = 0.3 * dx;  // m
  const kernels::QuinticMod<2> W(h);
  // A jittered block of fluid, 12 × 8, above two rows of wall, 16 wide, one fluid particle removed;
  // every particle moving (the wall too, so that its velocity enters as it would for a moving wall).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), speed(-0.3, 0.3);
  std::vector<Vec<2>> x, v;
  std::vector<Kind> kind;
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 16; ++col) x.emplace_back((col - 2) * dx, -(row + 1) * dx), kind.push_back(Kind::Wall);
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 12; ++col)
      x.emplace_back(col * dx + jitter(rng), row * dx + jitter(rng)), kind.push_back(Kind::Fluid);
  kind[40] = Kind::Removed;
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) v.emplace_back(speed(rng), speed(rng));
  std::vector<double> mass(n), rho(n);
  for (std::size_t i = 0; i < n; ++i) mass[i] = 1000.0 * dx * dx * (1.0 + 0.01 * speed(rng)), rho[i] = 1000.0 + speed(rng);

  engine::CellListSearch<2> cells;
  cells.build(x, W.support() + skin, kind);
  engine::NeighbourList list;
  engine::build_neighbour_list<2>(cells, x, kind, W.support() + skin, 0.0, list);
  const auto state = test::pair_state<2>(x, mass, rho, std::vector<double>(n, 0.0));
  const auto motion = test::pair_motion<2>(v);

  // The direct sum: i's partners within the support, every kind for a fluid row, fluid for a wall row.
  std::vector<double> expected(n, 0.0), magnitude(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] == Kind::Removed) continue;
    for (std::size_t j = 0; j < n; ++j) {
      const Vec<2> xij = x[i] - x[j];
      const double r = xij.norm();
      const bool partner = kind[i] == Kind::Fluid ? kind[j] != Kind::Removed : kind[j] == Kind::Fluid;
      if (j == i || !partner || r >= W.support()) continue;
      const double term = mass[j] * W.dW(r) / r * (v[i] - v[j]).dot(xij);
      expected[i] += term, magnitude[i] += std::abs(term);
    }
  }
  // Both of the force loop's pressure forms (the tensile control's and eq. 2's sum form) sum it.
  for (const bool control : {false, true}) {
    CAPTURE(control);
    std::vector<double> rate(n, std::numeric_limits<double>::quiet_NaN()), nearest(n);
    std::vector<Vec<2>> acceleration(n);
    test::fluid_forces<2>(list, W, {1e-6, 0.01 * h * h}, {}, {control}, kind, state, motion, {},
                          std::vector<double>(n, 0.0), {}, {}, acceleration, nearest, rate);
    engine::add_wall_continuity<2>({0, n}, list, W, kind, state, motion, rate);
    std::size_t wall_rows = 0, fluid_rows_with_wall = 0;
    for (std::size_t i = 0; i < n; ++i) {
      CAPTURE(i);
      // The same terms in another order: rounding only, against the sum of their magnitudes.
      CHECK(std::abs(rate[i] - expected[i]) <= 1e-13 * magnitude[i]);
      wall_rows += kind[i] == Kind::Wall && magnitude[i] > 0;
      fluid_rows_with_wall += kind[i] == Kind::Fluid && !list.of(i, engine::Segment::WallNear).empty();
    }
    CHECK(rate[40] == 0.0);  // the removed particle: no rate, and no part in anyone's
    CHECK(wall_rows > 10);   // both parts are exercised
    CHECK(fluid_rows_with_wall > 10);
  }
}
