// The memory estimate (engine/memory_estimate.cpp) against a hand count, and the limit a job can
// set for itself.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "engine/memory_estimate.hpp"

using namespace sph;

namespace {
// The 3D impact's model at h/dx = 2: the modified quintic's support 2h = 4 dx, the cohesion's
// 2 h̃ = 3.6 h = 7.2 dx, a skin of 0.3 dx.
engine::Model impact_model(engine::Integrator integrator) {
  engine::Model m;
  m.dx = 1e-4;
  m.h = 2 * m.dx;
  m.cohesion = true;
  m.tension_h = 1.8 * m.h;
  m.skin = 0.3 * m.dx;
  m.integrator = integrator;
  return m;
}
}  // namespace

TEST_CASE("the estimate counts an interior particle's partners within support + skin, 4 bytes an entry") {
  engine::Model m = impact_model(engine::Integrator::KickDriftKick);
  m.tension_diagnostics = true;  // rho~ reads the list's wide segment
  const auto e = engine::estimate_memory<3>(1000, 500, m);
  // Hand count: (4/3) π (r/dx)³ − 1 lattice points within r.
  const double near = 4.0 / 3.0 * std::numbers::pi * std::pow(4.3, 3) - 1, wide = 4.0 / 3.0 * std::numbers::pi * std::pow(7.5, 3) - 1;
  CHECK(e.fluid_near == doctest::Approx(near).epsilon(1e-12));  // 332.0
  CHECK(e.fluid_wide == doctest::Approx(wide).epsilon(1e-12));  // 1766.1
  CHECK(e.wall_near == doctest::Approx(near / 2).epsilon(1e-12));
  CHECK(e.entries == doctest::Approx(1000 * wide + 500 * near / 2).epsilon(1e-12));
  CHECK(e.cluster_pairs == doctest::Approx(1000 * wide / 64).epsilon(1e-12));
  CHECK(e.list_bytes == doctest::Approx(4 * e.entries + 1500 * 32 + 4 * e.cluster_pairs).epsilon(1e-12));  // 4 offsets a row
  CHECK(e.workspace_bytes == doctest::Approx(e.list_bytes - 4 * e.cluster_pairs).epsilon(1e-12));
  CHECK(e.cache_bytes == doctest::Approx(8 * (1000 * near + 500 * near / 2)).epsilon(1e-12));
  CHECK(e.total_bytes() == doctest::Approx(e.particle_bytes + e.list_bytes + e.workspace_bytes + e.cache_bytes));
}

TEST_CASE("the default cohesion runs on the cluster list: the neighbour list has no wide rows") {
  const engine::Model m = impact_model(engine::Integrator::KickDriftKick);
  const auto e = engine::estimate_memory<3>(1000, 500, m);
  const double wide = 4.0 / 3.0 * std::numbers::pi * std::pow(7.5, 3) - 1;
  CHECK(e.fluid_wide == e.fluid_near);
  CHECK(e.cluster_pairs == doctest::Approx(1000 * wide / 64).epsilon(1e-12));
}

TEST_CASE("Verlet keeps no pair cache, and a run without cohesion has no wide rows") {
  engine::Model m = impact_model(engine::Integrator::Verlet);
  m.cohesion = false;
  const auto e = engine::estimate_memory<2>(100, 0, m);
  CHECK(e.cache_bytes == 0.0);
  CHECK(e.fluid_wide == e.fluid_near);
  CHECK(e.fluid_near == doctest::Approx(std::numbers::pi * 4.3 * 4.3 - 1).epsilon(1e-12));
  CHECK(e.wall_near == 0.0);
  CHECK(e.cluster_pairs == 0.0);
}

TEST_CASE("SPHDROP_MEMORY_LIMIT sets the memory a run may use, and without it MemAvailable does") {
  ::setenv("SPHDROP_MEMORY_LIMIT", "1.5e9", 1);
  CHECK(engine::available_memory() == doctest::Approx(1.5e9));
  ::unsetenv("SPHDROP_MEMORY_LIMIT");
  const auto available = engine::available_memory();
  REQUIRE(available.has_value());  // Linux: /proc/meminfo
  CHECK(*available > 1e6);
  CHECK(*available != doctest::Approx(1.5e9));
}
