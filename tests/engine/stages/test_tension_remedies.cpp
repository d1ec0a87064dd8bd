// The model options that keep the Tait tension from pairing particles (engine/stages/
// equation_of_state, fluid_forces with density_diffusion's term, cohesion), each on two particles against a
// hand computation.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/stages/attraction.hpp"
#include "engine/stages/cohesion.hpp"
#include "engine/stages/density_diffusion.hpp"
#include "engine/stages/equation_of_state.hpp"
#include "engine/stages/fluid_forces.hpp"
#include "support/fluid_forces.hpp"
#include "support/diffusion_rate.hpp"
#include "support/pair_state.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/quintic_mod.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

namespace {
// Two fluid particles 0 and 1, each the other's only neighbour, in the narrow segment (`near`)
// or in the wide one only.
engine::NeighbourList pair_list(bool near) {
  engine::NeighbourList list;
  list.index = {1, 0};
  for (std::uint64_t i = 0; i < 2; ++i) list.rows.push_back({i, i, near ? i + 1 : i, i + 1});
  return list;
}
constexpr double dx = 1e-4, h = 2 * dx, m = 1e-9;  // m, m, kg
const Vec<3> x0(0, 0, 0), x1(0.6 * dx, 0, 0);      // x_01 = −0.6 dx e_x
}  // namespace

TEST_CASE("equation of state: with split tension the pressure kernel gets p+ and the tension field p-") {
  const engine::Tait eos(1000.0, 10.0, 7.0);
  const std::vector<double> density{990.0, 1010.0};
  std::vector<double> p(2), p_rho2(2), t_rho2(2);
  engine::equation_of_state({0, 2}, eos, true, density, p, p_rho2, t_rho2);
  REQUIRE(p[0] < 0.0);
  REQUIRE(p[1] > 0.0);
  CHECK(p_rho2[0] == 0.0);
  CHECK(t_rho2[0] == doctest::Approx(p[0] / (990.0 * 990.0)));
  CHECK(p_rho2[1] == doctest::Approx(p[1] / (1010.0 * 1010.0)));
  CHECK(t_rho2[1] == 0.0);
  engine::equation_of_state({0, 2}, eos, false, density, p, p_rho2, {});
  CHECK(p_rho2[0] == doctest::Approx(p[0] / (990.0 * 990.0)));  // eq. 4 as the paper has it
  // The clipped internal energy is the integral of max(p, 0)/ρ²: zero below ρ0, e(ρ) above.
  CHECK(eos.compression_energy(990.0) == 0.0);
  CHECK(eos.compression_energy(1010.0) == eos.internal_energy(1010.0));
}

TEST_CASE("artificial stress: two particles in tension repel by m (R_i + R_j) f^4 |dW/dr|") {
  const kernels::QuinticMod<3> W(h);
  const auto list = pair_list(true);
  const std::vector<Kind> kind{Kind::Fluid, Kind::Fluid};
  const std::vector<Vec<3>> x{x0, x1}, v{Vec<3>::Zero(), Vec<3>::Zero()};
  const std::vector<double> mass{m, m}, rho{1000.0, 1000.0}, none{0.0, 0.0};
  const std::vector<double> tension{-2.0e-3, -1.0e-3};  // min(p, 0)/ρ², m⁵/(kg s²)
  const engine::ViscosityModel viscosity{0.0, 0.01 * h * h};
  const double eps = 0.2;
  std::vector<Vec<3>> a(2);
  std::vector<double> nearest(2);
  test::fluid_forces<3>(list, W, viscosity, {eps, W.W(dx)}, {}, kind, test::pair_state<3>(x, mass, rho, none), test::pair_motion<3>(v), {}, none, tension, {}, a,
                          nearest);
  const double r = 0.6 * dx, f = W.W(r) / W.W(dx);
  // The stage also reports each particle's nearest fluid partner: the other one, 0.6 dx away.
  CHECK(nearest[0] == doctest::Approx(r).epsilon(1e-14));
  CHECK(nearest[1] == doctest::Approx(r).epsilon(1e-14));
  const double expected = m * eps * (2.0e-3 + 1.0e-3) * std::pow(f, 4) * std::abs(W.dW(r));
  // Particle 0 is pushed away from 1 (towards −x), 1 the other way, equally (momentum).
  CHECK(a[0][0] == doctest::Approx(-expected));
  CHECK(a[1][0] == doctest::Approx(expected));
  // Without ε the same tension field does nothing through the pressure kernel's stress term.
  test::fluid_forces<3>(list, W, viscosity, {0.0, W.W(dx)}, {}, kind, test::pair_state<3>(x, mass, rho, none), test::pair_motion<3>(v), {}, none, tension, {}, a,
                          nearest);
  CHECK(a[0].norm() == 0.0);
}

TEST_CASE("tensile instability control: a uniform tension pulls no pair together, a gradient acts as p_j - p_i") {
  const kernels::QuinticMod<3> W(h);
  const auto list = pair_list(true);
  const std::vector<Kind> kind{Kind::Fluid, Kind::Fluid};
  const std::vector<Vec<3>> x{x0, x1}, v{Vec<3>::Zero(), Vec<3>::Zero()};
  const std::vector<double> mass{m, m}, rho{990.0, 995.0}, none{0.0, 0.0};
  const engine::ViscosityModel viscosity{0.0, 0.01 * h * h};
  const auto forces = [&](const std::vector<double>& p, const engine::TensileControl& control) {
    const std::vector<double> p_rho2{p[0] / (rho[0] * rho[0]), p[1] / (rho[1] * rho[1])};
    std::vector<Vec<3>> a(2);
    std::vector<double> nearest(2);
    test::fluid_forces<3>(list, W, viscosity, {}, control, kind, test::pair_state<3>(x, mass, rho, p_rho2), test::pair_motion<3>(v), {}, p, none, {}, a,
                            nearest);
    CHECK(nearest[0] == doctest::Approx(0.6 * dx).epsilon(1e-14));  // the control's pass reports it too
    return a;
  };
  // Two particles alone have C ≈ 0.1: `interior = 0` counts them as inside the liquid.
  const engine::TensileControl inside{true, 0.0}, surface{true, 2.0};
  const std::vector<double> uniform{-1000.0, -1000.0};  // Pa
  const auto plain = forces(uniform, {});
  CHECK(plain[0][0] > 0.0);  // eq. 2's sum form: particle 0 is pulled towards 1 (at +x)
  CHECK(forces(uniform, inside)[0].norm() == 0.0);
  CHECK(forces(uniform, surface)[0] == plain[0]);  // at a free surface the sum form stays
  // A gradient: −m (p_j − p_i)/(ρ_i ρ_j) (dW/dr / r) x_ij for each particle in tension.
  const std::vector<double> graded{-1000.0, -400.0};
  const auto a = forces(graded, inside);
  const double r = 0.6 * dx, F = W.dW(r) / r;
  CHECK(a[0][0] == doctest::Approx(-m * (graded[1] - graded[0]) / (rho[0] * rho[1]) * F * (x0 - x1)[0]));
  CHECK(a[1][0] == doctest::Approx(-m * (graded[0] - graded[1]) / (rho[0] * rho[1]) * F * (x1 - x0)[0]));
  CHECK(a[0][0] < 0.0);  // 0, at the lower pressure, is pushed away from 1 (towards −x)
  // A particle in compression keeps the sum form.
  const std::vector<double> mixed{-1000.0, 500.0};
  CHECK(forces(mixed, inside)[1] == forces(mixed, {})[1]);
}

TEST_CASE("tension kernel: the Tait tension adds to the cohesion through W~, -m (s_i + s_j) dW~/dr") {
  const kernels::CubicSpline<3> W_tension(1.8 * h);
  const auto list = pair_list(false);
  const std::vector<Kind> kind{Kind::Fluid, Kind::Fluid};
  const std::vector<Vec<3>> x{x0, Vec<3>(1.5 * h, 0, 0)};  // beyond the pressure kernel, inside W~
  const std::vector<double> mass{m, m}, tension{-2.0e-3, -1.0e-3};
  const double k = 1e-3;
  std::vector<Vec<3>> plain(2), routed(2);
  engine::attraction<3>({0, 2}, list, engine::Segment::FluidWide, W_tension, k, kind, x, mass, plain);
  engine::cohesion<3>({0, 2}, list, W_tension, k, kind, x, mass, tension, routed);
  const double dW = W_tension.dW(1.5 * h);  // < 0
  REQUIRE(dW < 0.0);
  // p̃/ρ̃² = −k for each, plus min(p, 0)/ρ²: −m (s_0 + s_1) (dW~/r) x_01 with x_01 = −r e_x, so
  // both pull 0 towards 1 (+x).
  CHECK(plain[0][0] > 0.0);
  CHECK(plain[0][0] == doctest::Approx(m * (-2 * k) * dW));
  CHECK(routed[0][0] == doctest::Approx(m * (-2 * k - 3.0e-3) * dW));
  CHECK(routed[1][0] == doctest::Approx(-routed[0][0]));
}

TEST_CASE("density diffusion (Fourtakas form): the denser particle loses what the lighter gains, at the hand-computed rate") {
  const kernels::QuinticMod<3> W(h);
  const auto list = pair_list(true);
  const std::vector<Kind> kind{Kind::Fluid, Kind::Fluid};
  const std::vector<Vec<3>> x{x0, x1};
  const std::vector<double> mass{m, m}, rho{1000.0, 1010.0};
  const engine::DensityDiffusion delta{0.1, h, 10.0, 1000.0, 0.0, 0.01 * h * h};
  auto rate = test::diffusion_rate<3>(list, W, delta, kind, x, mass, rho);
  const double r = 0.6 * dx, F = W.dW(r) / r;
  const double expected0 = 2 * 0.1 * h * 10.0 * (m / 1010.0) * 10.0 * (-F) * r * r / (r * r + delta.eta2);
  CHECK(rate[0] == doctest::Approx(expected0));
  CHECK(rate[0] > 0.0);
  // Antisymmetric with volume weights, Σ_i V_i D_i = 0: diffusion moves density, creates none.
  CHECK(rate[1] == doctest::Approx(-expected0 * 1010.0 / 1000.0));
  // Under gravity the hydrostatic difference is not diffused: particle 1 placed below 0 by the
  // height whose hydrostatic excess ρ0 g Δz / c0² is exactly its density excess sees none.
  const double g = 9.81, c0 = 1.0, excess = 1.0;     // kg/m³
  const double depth = excess * c0 * c0 / (1000.0 * g);  // 0.10 mm, inside the support
  const std::vector<Vec<3>> stacked{x0, Vec<3>(0, 0, -depth)};
  const std::vector<double> hydrostatic_rho{1000.0, 1000.0 + excess};
  const engine::DensityDiffusion with_gravity{0.1, h, c0, 1000.0, g, 0.01 * h * h};
  const engine::DensityDiffusion without_gravity{0.1, h, c0, 1000.0, 0.0, 0.01 * h * h};
  rate = test::diffusion_rate<3>(list, W, without_gravity, kind, stacked, mass, hydrostatic_rho);
  const double plain = rate[0];
  REQUIRE(plain > 0.0);
  rate = test::diffusion_rate<3>(list, W, with_gravity, kind, stacked, mass, hydrostatic_rho);
  CHECK(std::abs(rate[0]) < 1e-9 * plain);  // rounding of ρ0 g Δz / c0² against 1 kg/m³
}
