// The wall options (engine/stages/wall_pressure, wall_forces with tangential friction, the
// integrators' tangential drag), each on two or three particles against a hand computation.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/stages/integrate.hpp"
#include "engine/stages/wall_forces.hpp"
#include "engine/stages/wall_pressure.hpp"
#include "kernels/quintic_mod.hpp"
#include "support/pair_state.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

namespace {
constexpr double dx = 1e-4, h = 2 * dx, m = 1e-9;

// The list of fluid particle 0 with one wall partner, particle 1 (whose own row is empty).
engine::NeighbourList fluid_above_wall_particle() {
  engine::NeighbourList list;
  list.index = {1};
  list.rows = {{0, 1, 1, 1}, {1, 1, 1, 1}};
  return list;
}
}  // namespace

TEST_CASE("extrapolated wall pressure: the fluid's pressure plus its hydrostatic head, weighted by W") {
  // Wall particle 0 below two fluid particles 1 and 2; the wall row lists both (fluid segment).
  engine::NeighbourList list;
  list.index = {1, 2};
  list.rows = {{0, 0, 2, 2}, {2, 2, 2, 2}, {2, 2, 2, 2}};
  const kernels::QuinticMod<3> W(h);
  const engine::Tait eos(1000.0, 10.0, 7.0);
  const std::vector<Kind> kind{Kind::Wall, Kind::Fluid, Kind::Fluid};
  const std::vector<Vec<3>> x{Vec<3>(0, 0, 0), Vec<3>(0, 0, dx), Vec<3>(dx, 0, 2 * dx)};
  std::vector<double> rho{1000.0, 1001.0, 1002.0}, p{0.0, 300.0, 500.0}, p_rho2(3, 0.0);
  const double g = 9.81;
  engine::wall_pressure<3>({0, 3}, list, W, eos, g, kind, x, rho, p, p_rho2);
  const double w1 = W.W(dx), w2 = W.W(std::sqrt(5.0) * dx);
  const double expected = (300.0 * w1 + 500.0 * w2 + g * (1001.0 * dx * w1 + 1002.0 * 2 * dx * w2)) / (w1 + w2);
  CHECK(p[0] == doctest::Approx(expected));
  CHECK(rho[0] == doctest::Approx(1000.0 * std::pow(expected / eos.b + 1.0, 1.0 / 7.0)));
  CHECK(p_rho2[0] == doctest::Approx(expected / (rho[0] * rho[0])));
  CHECK(p[1] == 300.0);  // fluid particles are read, never written
  // A fluid in tension does not make the wall pull: p_w is clipped at zero.
  p = {0.0, -3000.0, -3000.0};
  engine::wall_pressure<3>({0, 3}, list, W, eos, 0.0, kind, x, rho, p, p_rho2);
  CHECK(p[0] == 0.0);
  CHECK(rho[0] == 1000.0);
}

TEST_CASE("tangential wall friction: the drag leaves the normal velocity alone") {
  // Fluid particle 0 above wall particle 1, moving along and towards the wall.
  const engine::NeighbourList list = fluid_above_wall_particle();
  const kernels::QuinticMod<3> W(h);
  const std::vector<Kind> kind{Kind::Fluid, Kind::Wall};
  const std::vector<Vec<3>> x{Vec<3>(0.3 * dx, 0, dx), Vec<3>(0, 0, 0)};
  const std::vector<Vec<3>> v{Vec<3>(0.5, 0.0, -0.2), Vec<3>::Zero()};
  const std::vector<double> mass{m, m}, rho{1000.0, 1000.0}, p_rho2{0.0, 0.0};
  std::vector<Vec<3>> a(2), normal(2);
  std::vector<double> drag(2);
  const engine::WallFriction friction{1e-2, 0.01 * h * h, engine::WallDrag::Implicit, 0, 0, 0, true};
  engine::wall_forces<3>({0, 2}, list, W, friction, kind, test::pair_state<3>(x, mass, rho, p_rho2), v, a, drag, normal);
  // The normal points from the wall particle to the fluid one (one wall partner).
  const Vec<3> n = (x[0] - x[1]).normalized();
  CHECK((normal[0] - n).norm() < 1e-12);
  REQUIRE(drag[0] > 0.0);
  // One implicit half kick without other forces: the normal component is unchanged, the
  // tangential one decays by exp(−λ τ).
  std::vector<Vec<3>> velocity = v, zero(2, Vec<3>::Zero());
  const double dt = 1e-6;
  engine::kdk_close<3>({0, 2}, dt, kind, zero, drag, normal, velocity);
  const Vec<3> v_t = v[0] - v[0].dot(n) * n;
  CHECK(velocity[0].dot(n) == doctest::Approx(v[0].dot(n)));
  CHECK((velocity[0] - velocity[0].dot(n) * n - std::exp(-drag[0] * 0.5 * dt) * v_t).norm() < 1e-12);
  // Without the normal the whole velocity decays (eq. 3 as the paper has it).
  velocity = v;
  engine::kdk_close<3>({0, 2}, dt, kind, zero, drag, {}, velocity);
  CHECK((velocity[0] - std::exp(-drag[0] * 0.5 * dt) * v[0]).norm() < 1e-12);
}

TEST_CASE("artificial viscosity against the wall: Monaghan's term on approach, none on retreat") {
  // Fluid particle 0 above wall particle 1 (at rest), no pressure and no wall viscosity, so the
  // acceleration is −m_j Π_ij ∇_i W_ij alone, Π_ij = −α c0 h (v_ij·x_ij) / (ρ̄ (r² + η²)).
  const engine::NeighbourList list = fluid_above_wall_particle();
  const kernels::QuinticMod<3> W(h);
  const std::vector<Kind> kind{Kind::Fluid, Kind::Wall};
  const std::vector<Vec<3>> x{Vec<3>(0.3 * dx, 0, 1.6 * dx), Vec<3>(0, 0, 0)};
  const std::vector<double> mass{m, m}, rho{1000.0, 1010.0}, p_rho2{0.0, 0.0};
  const double alpha = 0.1, c0 = 15.0, eta2 = 0.01 * h * h;
  const engine::WallFriction friction{0.0, eta2, engine::WallDrag::Implicit, alpha, c0, h, false};
  const auto acceleration = [&](const Vec<3>& velocity) {
    const std::vector<Vec<3>> v{velocity, Vec<3>::Zero()};
    std::vector<Vec<3>> a(2), normal(2);
    std::vector<double> drag(2);
    engine::wall_forces<3>({0, 2}, list, W, friction, kind, test::pair_state<3>(x, mass, rho, p_rho2), v, a, drag, normal);
    return a[0];
  };
  const Vec<3> xij = x[0] - x[1], approach(0.4, 0.0, -0.5);
  const double r = xij.norm(), vx = approach.dot(xij);
  REQUIRE(vx < 0.0);
  const double pi_ij = -alpha * c0 * h * vx / (0.5 * (rho[0] + rho[1]) * (r * r + eta2));
  const Vec<3> expected = -m * pi_ij * W.dW(r) / r * xij;
  const Vec<3> a = acceleration(approach);
  CHECK((a - expected).norm() < 1e-9 * expected.norm());
  CHECK(a.dot(xij) > 0.0);  // it pushes the approaching particle back from the wall
  CHECK(acceleration(-approach).norm() == 0.0);  // a retreating particle feels nothing
}
