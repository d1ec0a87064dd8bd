#include "time_step.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace sph::engine {

template <int D>
Extremes fluid_extremes(IndexRange range, std::span<const Kind> kind, std::span<const Vec<D>> velocity,
                        std::span<const Vec<D>> acceleration) {
  Extremes e;
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid)
      e = join(e, {velocity[i].squaredNorm(), acceleration[i].squaredNorm()});
  return e;
}

TimeStep choose_time_step(const Model& m, const Extremes& e) {
  if (m.fixed_dt > 0.0) return {m.fixed_dt, Criterion::Fixed};
  constexpr double inf = std::numeric_limits<double>::infinity();
  TimeStep best{m.cfl * m.h / (m.c0 + std::sqrt(e.speed2)), Criterion::Acoustic};
  auto consider = [&](double dt, Criterion c) {
    if (dt < best.dt) best = {dt, c};
  };
  consider(m.nu > 0 ? m.viscous_factor * m.h * m.h / m.nu : inf, Criterion::Viscous);
  if (m.wall && m.wall_drag == WallDrag::Explicit && m.wall_viscosity > 0)
    consider(m.viscous_factor * m.h * m.h / m.wall_viscosity, Criterion::WallViscous);
  consider(e.acceleration2 > 0 ? m.force_factor * std::sqrt(m.h / std::sqrt(e.acceleration2)) : inf,
           Criterion::Force);
  if (m.cohesion && m.sigma_for_time_step > 0)
    consider(m.capillary_factor *
                 std::sqrt(m.rho0 * m.h * m.h * m.h / (2.0 * std::numbers::pi * m.sigma_for_time_step)),
             Criterion::Capillary);
  return best;
}

template Extremes fluid_extremes<2>(IndexRange, std::span<const Kind>, std::span<const Vec<2>>,
                                    std::span<const Vec<2>>);
template Extremes fluid_extremes<3>(IndexRange, std::span<const Kind>, std::span<const Vec<3>>,
                                    std::span<const Vec<3>>);

}  // namespace sph::engine
