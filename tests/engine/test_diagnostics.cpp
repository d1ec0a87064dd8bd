// engine/diagnostics.cpp: the kinetic energy of particle-scale velocity noise about the
// neighbours' mean and beyond a local linear fit, on a drop at rest given chosen velocity fields;
// the cohesion's energy and pair count.
#include <doctest/doctest.h>

#include "engine/diagnostics.hpp"
#include "kernels/cubic_spline.hpp"
#include "support/scenes.hpp"

using namespace sph;
using engine::Vec;

namespace {
// A still drop of 2 mm (2D dx 0.05 mm, 3D 0.1 mm; h = 2 dx) with velocities v(position, id): its
// velocity noise and its kinetic energy.
template <int D, class Field>
engine::Simulation<D> drop_with(Field&& field) {
  auto setup = test::build_scene<D>("still-drop", {{"d0", "2e-3"}});
  auto& p = setup.particles;
  for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] = field(p.position[i], p.id[i]);
  return engine::Simulation<D>(std::move(setup.particles), setup.model);
}
template <int D, class Field>
std::pair<double, double> noise_and_kinetic(Field&& field) {
  const auto sim = drop_with<D>(field);
  return {engine::velocity_noise(sim).about_mean, engine::energy(sim).kinetic};
}
}  // namespace

TEST_CASE_TEMPLATE("velocity noise: none in a uniform flow, little in a rotation, nearly all of random ±u", V,
                   Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const V u = V::Constant(0.3);  // m/s

  // A uniform velocity is its own neighbourhood mean: nothing but rounding is left.
  const auto [uniform_noise, uniform_kinetic] = noise_and_kinetic<D>([&](const V&, std::uint32_t) { return u; });
  CHECK(uniform_kinetic > 0.0);
  CHECK(uniform_noise <= 1e-20 * uniform_kinetic);

  // A rigid rotation is linear in position: the weighted mean misses v_i only by ω × (centroid
  // offset), zero where the neighbourhood is symmetric and under h within 2h of the free surface,
  // so the noise share scales as (h/R)² (0.1 in 2D, 0.2 in 3D here). Measured: 0.02% (2D) and
  // 0.2% (3D). A mean normalised wrongly, ṽ = c v, leaves (1 − c)² of it: over 2% for |1 − c| > 0.15.
  const auto rotation = [](const V& x, std::uint32_t) {
    V v = V::Zero();
    v[0] = -1000.0 * x[1], v[1] = 1000.0 * x[0];  // ω = 1000 rad/s about the drop's centre (the origin)
    return v;
  };
  const auto [rotation_noise, rotation_kinetic] = noise_and_kinetic<D>(rotation);
  MESSAGE("rotation: noise / kinetic = " << rotation_noise / rotation_kinetic);
  CHECK(rotation_noise < 0.02 * rotation_kinetic);

  // Alternating ±u by particle id: the neighbours' mean is near zero, so nearly all the kinetic
  // energy is noise (measured 99.9%; the self weight alone, some 4% of the mean, would keep 8%).
  const auto [random_noise, random_kinetic] =
      noise_and_kinetic<D>([&](const V&, std::uint32_t id) { return id % 2 ? u : V(-u); });
  MESSAGE("random ±u: noise / kinetic = " << random_noise / random_kinetic);
  CHECK(random_noise > 0.6 * random_kinetic);
}

TEST_CASE_TEMPLATE("velocity noise beyond a linear fit: none in any linear flow, nearly all of random ±u", V,
                   Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  // A linear flow with a strong gradient, as in a spreading sheet: a radial stretch plus a shear,
  // v = G x with G of order v0/R (1000 1/s), and an offset. The mean misses v_i by G times the
  // centroid offset near the free surface (up to h), so it reads part of it as noise; the fit
  // reproduces every linear field, so what is left is rounding (1e-12 of the kinetic energy is
  // 1e-6 of the speed, far above double rounding on sums of some 300 terms of order 1).
  const auto linear = [](const V& x, std::uint32_t) {
    V v = V::Constant(0.1);
    v[0] += 1000.0 * x[0] + 500.0 * x[D - 1];
    v[D - 1] += -1000.0 * (D - 1) * x[D - 1];
    return v;
  };
  const auto sim = drop_with<D>(linear);
  const double kinetic = engine::energy(sim).kinetic;
  const auto [mean_noise, fit_noise] = engine::velocity_noise(sim);
  MESSAGE("linear flow: noise / kinetic about the mean " << mean_noise / kinetic << ", about the fit "
                                                         << fit_noise / kinetic);
  CHECK(mean_noise > 1e-4 * kinetic);  // the mean's surface bias, which the fit removes
  CHECK(fit_noise < 1e-12 * kinetic);

  // Alternating ±u by particle id: no linear field fits it, so the fit, like the mean, leaves
  // nearly all of it (1 + D parameters over some 40 (2D) and 300 (3D) weighted neighbours absorb a
  // few percent; measured: see the message).
  const V u = V::Constant(0.3);
  const auto noisy = drop_with<D>([&](const V&, std::uint32_t id) { return id % 2 ? u : V(-u); });
  const double noisy_kinetic = engine::energy(noisy).kinetic;
  const auto [noisy_mean, noisy_fit] = engine::velocity_noise(noisy);
  MESSAGE("random ±u: noise / kinetic about the fit " << noisy_fit / noisy_kinetic << ", about the mean "
                                                      << noisy_mean / noisy_kinetic);
  CHECK(noisy_fit > 0.6 * noisy_kinetic);
}

// The cohesion's energy and pair count run on the cluster list (the neighbour list has no wide
// segment where the cohesion does not need one): against a direct sum over every pair of fluid
// particles.
TEST_CASE_TEMPLATE("cohesion energy and pair count on the cluster list equal the direct sum over all pairs", V,
                   Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  const auto sim = drop_with<D>([](const Vec<D>&, std::size_t) { return Vec<D>::Zero(); });
  const auto& p = sim.particles();
  const engine::Model& m = sim.model();
  REQUIRE(m.cohesion_on_clusters());
  // The default drop's list stops at the pressure kernel's radius.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == engine::Kind::Fluid)
      REQUIRE(sim.neighbours().of(i, engine::Segment::FluidWide).size() ==
              sim.neighbours().of(i, engine::Segment::FluidNear).size());
  const kernels::CubicSpline<D> W(m.tension_h);
  double potential = 0.0, pairs = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j || p.kind[i] != engine::Kind::Fluid || p.kind[j] != engine::Kind::Fluid) continue;
      const double r = (p.position[i] - p.position[j]).norm();
      if (r >= W.support()) continue;
      potential -= m.cohesion_k * p.mass[i] * p.mass[j] * W.W(r);
      pairs += 1.0;
    }
  REQUIRE(pairs > 100.0 * static_cast<double>(p.count(engine::Kind::Fluid)));
  CHECK(engine::cohesion_pairs(sim) == pairs);  // a count: exact
  // The same ~1e7 terms of one sign in another order: rounding of order 1e-15 relative; 1e-12
  // leaves room and still fails on any pair missed or counted once (≥ 1e-8 of the sum).
  CHECK(engine::energy(sim).cohesion == doctest::Approx(potential).epsilon(1e-12));
}
