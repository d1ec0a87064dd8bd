// δ-SPH's Antuono form (engine/stages/density_gradient, density_diffusion in fluid_forces): the renormalised
// gradient is exact for a linear density, also where a free surface cuts the kernel, and the
// diffusion then leaves a linear density alone, which the Fourtakas form without gravity does not;
// with a memory it diffuses ρ − ρ̄ only, and leaves a liquid at rest alone whatever its density.
#include <doctest/doctest.h>

#include <cmath>

#include "engine/stages/density_diffusion.hpp"
#include "engine/stages/density_gradient.hpp"
#include "kernels/quintic_mod.hpp"
#include "support/diffusion_rate.hpp"
#include "support/pair_state.hpp"

using namespace sph;
using engine::Kind;
using engine::Vec;

namespace {
constexpr double dx = 1e-4, h = 2 * dx;  // m
const Vec<2> slope(3e4, -5e4);           // kg/m⁴: 3 and 5 kg/m³ per mm

// A square lattice of fluid below a free surface at y = 0, and each particle's fluid partners
// within the kernel's support, found by brute force.
struct Patch {
  std::vector<Vec<2>> x;
  std::vector<Kind> kind;
  std::vector<double> mass, density;
  engine::NeighbourList list;
  explicit Patch(double support) {
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 13; ++col) x.emplace_back(col * dx, -row * dx);
    const std::size_t n = x.size();
    kind.assign(n, Kind::Fluid);
    for (const auto& xi : x) {
      density.push_back(1000.0 + slope.dot(xi));
      mass.push_back(1000.0 * dx * dx);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t begin = list.index.size();
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && (x[i] - x[j]).norm() < support) list.index.push_back(static_cast<std::uint32_t>(j));
      list.rows.push_back({begin, begin, list.index.size(), list.index.size()});
    }
  }
  std::size_t at(int row, int col) const { return static_cast<std::size_t>(row * 13 + col); }
  std::vector<engine::PairState> state() const {
    return test::pair_state<2>(x, mass, density, std::vector<double>(x.size(), 0.0));
  }
};
}  // namespace

TEST_CASE("renormalised density gradient: exact for a linear density, inside and at a free surface") {
  const kernels::QuinticMod<2> W(h);
  const Patch patch(W.support());
  std::vector<Vec<2>> gradient(patch.x.size());
  engine::density_gradient<2>({0, patch.x.size()}, patch.list, W, patch.kind, patch.state(), gradient);
  // L renormalises for whatever neighbours a particle has, so only rounding is left (relative to
  // |∇ρ| ≈ 6e4 kg/m⁴, against sums of terms ~ρ/h ≈ 5e6): 1e-9 is far above it, far below any error
  // of the plain SPH gradient (which misses half the kernel at the surface: tens of percent).
  for (const auto i : {patch.at(3, 6), patch.at(0, 6), patch.at(0, 0), patch.at(6, 12)}) {
    CAPTURE(i);
    CHECK((gradient[i] - slope).norm() < 1e-9 * slope.norm());
  }
}

TEST_CASE("renormalised density gradient in 3D: exact for a linear density in a jittered block, at its faces, edges and corners") {
  // A 7 × 7 × 7 block, jittered so that no L_i is diagonal (every entry of the 3 × 3 solve counts).
  const kernels::QuinticMod<3> W(h);
  const Vec<3> slope3(3e4, -5e4, 2e4);  // kg/m⁴
  std::vector<Vec<3>> x;
  unsigned state = 12345;
  const auto jitter = [&] { state = state * 1103515245u + 12345u; return 0.2 * dx * ((state >> 16) / 32768.0 - 1.0); };
  for (int a = 0; a < 7; ++a)
    for (int b = 0; b < 7; ++b)
      for (int c = 0; c < 7; ++c) x.emplace_back(a * dx + jitter(), b * dx + jitter(), -c * dx + jitter());
  const std::size_t n = x.size();
  std::vector<double> mass(n, 1000.0 * dx * dx * dx), density;
  for (const auto& xi : x) density.push_back(1000.0 + slope3.dot(xi));
  engine::NeighbourList list;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t begin = list.index.size();
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && (x[i] - x[j]).norm() < W.support()) list.index.push_back(static_cast<std::uint32_t>(j));
    list.rows.push_back({begin, begin, list.index.size(), list.index.size()});
  }
  std::vector<Vec<3>> gradient(n);
  engine::density_gradient<3>({0, n}, list, W, std::vector<Kind>(n, Kind::Fluid),
                              test::pair_state<3>(x, mass, density, std::vector<double>(n, 0.0)), gradient);
  // As in 2D: rounding only, against sums of terms ~ρ/h.
  const auto at = [](int a, int b, int c) { return static_cast<std::size_t>((a * 7 + b) * 7 + c); };
  for (const auto i : {at(3, 3, 3), at(3, 3, 0), at(0, 3, 0), at(0, 0, 0), at(6, 6, 6)}) {
    CAPTURE(i);
    CHECK((gradient[i] - slope3).norm() < 1e-9 * slope3.norm());
  }
}

TEST_CASE("renormalised density gradient: a particle with one partner gets none") {
  const kernels::QuinticMod<2> W(h);
  engine::NeighbourList list;
  list.index = {1, 0};
  for (std::uint64_t i = 0; i < 2; ++i) list.rows.push_back({i, i, i + 1, i + 1});
  const std::vector<Kind> kind{Kind::Fluid, Kind::Fluid};
  const std::vector<Vec<2>> x{Vec<2>(0, 0), Vec<2>(dx, 0)};
  const std::vector<double> mass{1e-5, 1e-5}, rho{1000.0, 1001.0};
  std::vector<Vec<2>> gradient(2, Vec<2>(1, 1));
  engine::density_gradient<2>({0, 2}, list, W, kind, test::pair_state<2>(x, mass, rho, {0.0, 0.0}),
                              gradient);  // L has rank 1
  CHECK(gradient[0] == Vec<2>::Zero());
  CHECK(gradient[1] == Vec<2>::Zero());
}

TEST_CASE("density diffusion, Antuono form: a linear density is left alone, also at the surface") {
  const kernels::QuinticMod<2> W(h);
  const Patch patch(W.support());
  const std::size_t n = patch.x.size();
  std::vector<Vec<2>> gradient(n);
  engine::density_gradient<2>({0, n}, patch.list, W, patch.kind, patch.state(), gradient);
  const engine::DensityDiffusion delta{0.1, h, 20.0, 1000.0, 0.0, 0.01 * h * h};
  const auto antuono =
      test::diffusion_rate<2>(patch.list, W, delta, patch.kind, patch.x, patch.mass, patch.density, gradient);
  const auto fourtakas = test::diffusion_rate<2>(patch.list, W, delta, patch.kind, patch.x, patch.mass, patch.density);
  // At the surface the Fourtakas form (no gravity here) sees the one-sided difference of a linear
  // field and diffuses it; the Antuono form takes the linear part out of every pair.
  const std::size_t surface = patch.at(0, 6);
  REQUIRE(std::abs(fourtakas[surface]) > 1.0);  // kg/(m³ s)
  for (std::size_t i = 0; i < n; ++i) {
    CAPTURE(i);
    CHECK(std::abs(antuono[i]) < 1e-8 * std::abs(fourtakas[surface]));
  }
}

TEST_CASE("density diffusion with a memory: a liquid at rest is left alone, a fluctuation about the mean is diffused") {
  const kernels::QuinticMod<2> W(h);
  Patch patch(W.support());
  const std::size_t n = patch.x.size();
  // A curved density, as near a drop's surface, where Antuono's form (exact for linear fields only) diffuses.
  for (std::size_t i = 0; i < n; ++i) patch.density[i] = 1000.0 + 2e8 * patch.x[i].squaredNorm();  // +2.9 kg/m³ at the corner
  const engine::DensityDiffusion delta{0.1, h, 20.0, 1000.0, 0.0, 0.01 * h * h};
  const auto rate = [&](std::span<const double> mean) {
    std::vector<Vec<2>> gradient(n);
    const auto state = test::pair_state<2>(patch.x, patch.mass, patch.density, std::vector<double>(n, 0.0), mean);
    engine::density_gradient<2>({0, n}, patch.list, W, patch.kind, state, gradient);
    return test::diffusion_rate<2>(patch.list, W, delta, patch.kind, patch.x, patch.mass, patch.density, gradient, mean);
  };
  const auto plain = rate({});
  const std::size_t inside = patch.at(3, 6);
  REQUIRE(std::abs(plain[inside]) > 1.0);  // kg/(m³ s): about 2 δ h c0 ∇²ρ
  // At rest ρ̄ = ρ: nothing to diffuse, exactly.
  for (const double r : rate(patch.density)) CHECK(r == 0.0);
  // A uniform mean: the differences are ρ's own, so the rate is plain δ-SPH's (up to rounding).
  const auto uniform = rate(std::vector<double>(n, 1000.0));
  for (std::size_t i = 0; i < n; ++i) CHECK(uniform[i] == doctest::Approx(plain[i]).epsilon(1e-9).scale(1.0));
}

TEST_CASE("density diffusion's running mean relaxes towards rho by 1 - exp(-dt/tau) a step") {
  const std::vector<double> density{1010.0, 990.0};
  std::vector<double> mean{1000.0, 1000.0};
  const double tau = 2e-5;
  engine::update_density_mean({0, 2}, tau * std::log(2.0), tau, density, mean);  // half way
  CHECK(mean[0] == doctest::Approx(1005.0).epsilon(1e-14));
  CHECK(mean[1] == doctest::Approx(995.0).epsilon(1e-14));
  engine::update_density_mean({0, 2}, 50 * tau, tau, density, mean);  // e^-50: there
  CHECK(mean[0] == doctest::Approx(1010.0).epsilon(1e-14));
}
