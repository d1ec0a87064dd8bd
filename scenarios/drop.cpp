#include "drop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sph::scenarios {

using engine::Kind;
using engine::Vec;

namespace {
constexpr double pi = std::numbers::pi;

// Concentric rings r_k = (k + ½) δ, δ = R / round(R/dx), with round(2π r_k / δ) particles each.
std::size_t add_rings(engine::Particles<2>& p, const Drop<2>& drop, double dx, double rho0) {
  const int rings = std::max(1, static_cast<int>(std::lround(drop.radius / dx)));
  const double spacing = drop.radius / rings;
  std::size_t added = 0;
  for (int k = 0; k < rings; ++k) {
    const double r = (k + 0.5) * spacing;
    const int count = std::max(1, static_cast<int>(std::lround(2.0 * pi * r / spacing)));
    const double mass = rho0 * 2.0 * pi * r * spacing / count;  // ring area / count
    const double phase = 0.5 * (k % 2) * 2.0 * pi / count;      // stagger neighbouring rings
    for (int n = 0; n < count; ++n) {
      const double a = phase + 2.0 * pi * n / count;
      p.add(Kind::Fluid, mass, drop.centre + r * Vec<2>(std::cos(a), std::sin(a)), drop.velocity, rho0);
      ++added;
    }
  }
  return added;
}

// Concentric shells r_k = (k + ½) δ, each with round(4π r_k² / δ²) points on a Fibonacci spiral
// (near-uniform spacing), rotated shell to shell so points do not line up radially.
std::size_t add_shells(engine::Particles<3>& p, const Drop<3>& drop, double dx, double rho0) {
  const int shells = std::max(1, static_cast<int>(std::lround(drop.radius / dx)));
  const double spacing = drop.radius / shells;
  const double golden = pi * (3.0 - std::sqrt(5.0));
  std::size_t added = 0;
  for (int k = 0; k < shells; ++k) {
    const double r = (k + 0.5) * spacing;
    const int count = std::max(1, static_cast<int>(std::lround(4.0 * pi * r * r / (spacing * spacing))));
    const double volume = 4.0 / 3.0 * pi * (std::pow(k + 1.0, 3) - std::pow(k, 3.0)) * std::pow(spacing, 3);
    const double mass = rho0 * volume / count;
    const double twist = 0.7 * k;
    for (int n = 0; n < count; ++n) {
      const double z = count == 1 ? 0.0 : 1.0 - 2.0 * (n + 0.5) / count;
      const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double a = golden * n + twist;
      p.add(Kind::Fluid, mass, drop.centre + r * Vec<3>(ring * std::cos(a), ring * std::sin(a), z),
            drop.velocity, rho0);
      ++added;
    }
  }
  return added;
}

template <int D>
std::size_t add_lattice(engine::Particles<D>& p, const Drop<D>& drop, double dx, double rho0) {
  const int reach = static_cast<int>(std::ceil(drop.radius / dx));
  const double mass = rho0 * std::pow(dx, D);
  std::size_t added = 0;
  std::array<int, D> n{};
  auto visit = [&](auto&& self, int d) -> void {
    if (d == D) {
      Vec<D> offset;
      for (int k = 0; k < D; ++k) offset[k] = (n[k] + 0.5) * dx;
      if (offset.norm() <= drop.radius) p.add(Kind::Fluid, mass, drop.centre + offset, drop.velocity, rho0), ++added;
      return;
    }
    for (n[d] = -reach - 1; n[d] <= reach; ++n[d]) self(self, d + 1);
  };
  visit(visit, 0);
  return added;
}
}  // namespace

template <int D>
std::size_t add_drop(engine::Particles<D>& p, const Drop<D>& drop, double dx, double rho0) {
  if (drop.layout == Layout::Lattice) return add_lattice<D>(p, drop, dx, rho0);
  if constexpr (D == 2) return add_rings(p, drop, dx, rho0);
  else return add_shells(p, drop, dx, rho0);
}

template std::size_t add_drop<2>(engine::Particles<2>&, const Drop<2>&, double, double);
template std::size_t add_drop<3>(engine::Particles<3>&, const Drop<3>&, double, double);

}  // namespace sph::scenarios
