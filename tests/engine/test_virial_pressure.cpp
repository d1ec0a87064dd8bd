// The pair-virial pressure (engine/virial_pressure.cpp) against the forces the stages computed.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "engine/diagnostics.hpp"
#include "engine/virial_pressure.hpp"
#include "support/scenes.hpp"

using namespace sph;
using engine::Vec;

// For pair forces F_ij = −F_ji, ½ Σ_i Σ_j x_ij · F_ij = Σ_i x_i · F_i, so the virial summed over
// the particles, D Σ_i V_i P_i, is Σ m_i |v_i|² plus the moment of the forces the step applied.
// The drop moves as a whole (v_ij = 0: no viscous force) and a still drop has no wall or gravity,
// so pressure and cohesion are all the forces there are.
TEST_CASE_TEMPLATE("virial pressure: D Σ V_i P_i equals Σ m_i (|v_i|² + x_i · a_i) of the step", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  auto setup = test::build_scene<D>("still-drop");
  const Vec<D> u = Vec<D>::Constant(0.3);  // m/s, a kinetic pressure ρu² of some 100 Pa
  for (auto& v : setup.particles.velocity) v = u;
  setup.model.tension_diagnostics = true;  // the virial reads the cohesion's pairs from the list's wide segment
  setup.particles.velocity_previous = setup.particles.velocity;
  engine::Simulation<D> sim(std::move(setup.particles), setup.model);
  sim.step();  // the first kick-drift-kick pass evaluates the forces at the initial state
  const auto& p = sim.particles();
  std::vector<double> P(p.size());
  engine::virial_pressure<D>(sim, P);
  const Vec<D> centre = engine::fluid_centre_of_mass(p);
  const auto& a = sim.derivatives().acceleration;
  double moment = 0.0, kinetic = 0.0, virial = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double term = p.mass[i] * (p.position[i] - centre).dot(a[i]);
    moment += term;
    scale += std::abs(term);
    kinetic += p.mass[i] * p.velocity[i].squaredNorm();
    virial += D * p.mass[i] / p.density[i] * P[i];
  }
  MESSAGE("Σ m v² = " << kinetic << " J, Σ m x·a = " << moment << " J, D Σ V P = " << virial << " J");
  CHECK(std::abs(moment) > 0.0);
  // Both sides add the same pair products in different orders: agreement to rounding, far below
  // the 1e-3 that a wrong factor (½, D, a missing segment) would leave.
  CHECK(std::abs(kinetic + moment - virial) < 1e-9 * (scale + kinetic));
}

// Where the cohesion runs on the cluster list the neighbour list has no wide segment, and the
// virial, which reads the cohesion's pairs from it, says so instead of leaving them out.
TEST_CASE("virial pressure without the list's wide segment is refused") {
  auto setup = test::build_scene<3>("still-drop");
  REQUIRE(setup.model.cohesion_on_clusters());
  REQUIRE_FALSE(setup.model.needs_wide_list());
  engine::Simulation<3> sim(std::move(setup.particles), setup.model);
  std::vector<double> P(sim.particles().size());
  CHECK_THROWS_WITH_AS(engine::virial_pressure<3>(sim, P), doctest::Contains("tension_diagnostics"), std::logic_error);
}
