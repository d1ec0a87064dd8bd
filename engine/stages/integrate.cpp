#include "integrate.hpp"

#include <algorithm>
#include <cmath>

namespace sph::engine {

namespace {
// φ1(z) = (1 − e^{−z}) / z, evaluated without cancellation; φ1(0) = 1.
inline double phi1(double z) { return z > 1e-8 ? -std::expm1(-z) / z : 1.0 - 0.5 * z; }

// Exact solution of dv/dt = a − λ v over τ, from v0.
template <int D>
inline Vec<D> kick(const Vec<D>& v0, const Vec<D>& a, double lambda, double tau) {
  const double z = lambda * tau;
  return std::exp(-z) * v0 + (tau * phi1(z)) * a;
}

// The same with the drag on the components tangential to the wall alone (unit normal n): the
// normal components follow dv/dt = a.
template <int D>
inline Vec<D> kick(const Vec<D>& v0, const Vec<D>& a, double lambda, double tau, std::span<const Vec<D>> normal,
                   std::size_t i) {
  if (normal.empty() || lambda == 0.0) return kick<D>(v0, a, lambda, tau);
  const Vec<D>& n = normal[i];
  const double v_n = v0.dot(n), a_n = a.dot(n);
  return kick<D>(v0 - v_n * n, a - a_n * n, lambda, tau) + (v_n + tau * a_n) * n;
}
}  // namespace

template <int D>
void verlet_update(IndexRange range, double dt, bool corrector, double wall_density_floor,
                   std::span<const Kind> kind, std::span<const Vec<D>> acceleration,
                   std::span<const double> density_rate, std::span<const double> drag_rate,
                   std::span<const Vec<D>> drag_normal, std::span<Vec<D>> position, std::span<Vec<D>> velocity,
                   std::span<Vec<D>> velocity_previous, std::span<double> density,
                   std::span<double> density_previous) {
  const double span_dt = corrector ? dt : 2.0 * dt;
  for (std::size_t i = range.begin; i < range.end; ++i) {
    if (kind[i] == Kind::Removed) continue;
    const double rho_from = corrector ? density[i] : density_previous[i];
    double rho_next = rho_from + span_dt * density_rate[i];
    if (kind[i] == Kind::Wall) rho_next = std::max(rho_next, wall_density_floor);
    density_previous[i] = density[i];
    density[i] = rho_next;
    if (kind[i] != Kind::Fluid) continue;
    const Vec<D> v_from = corrector ? velocity[i] : velocity_previous[i];
    const Vec<D> v_next = kick<D>(v_from, acceleration[i], drag_rate[i], span_dt, drag_normal, i);
    position[i] += dt * velocity[i] + (0.5 * dt * dt) * acceleration[i];
    velocity_previous[i] = velocity[i];
    velocity[i] = v_next;
  }
}

template <int D>
void kdk_close(IndexRange range, double dt, std::span<const Kind> kind,
               std::span<const Vec<D>> acceleration, std::span<const double> drag_rate,
               std::span<const Vec<D>> drag_normal, std::span<Vec<D>> velocity) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid)
      velocity[i] = kick<D>(velocity[i], acceleration[i], drag_rate[i], 0.5 * dt, drag_normal, i);
}

template <int D>
void kdk_open(IndexRange range, double dt, std::span<const Kind> kind,
              std::span<const Vec<D>> acceleration, std::span<const double> drag_rate,
              std::span<const Vec<D>> drag_normal, std::span<Vec<D>> position, std::span<Vec<D>> velocity) {
  kdk_close<D>(range, dt, kind, acceleration, drag_rate, drag_normal, velocity);  // the same half kick
  for (std::size_t i = range.begin; i < range.end; ++i)
    if (kind[i] == Kind::Fluid) position[i] += dt * velocity[i];
}

template <int D>
void sum_accelerations(IndexRange range, std::span<const std::span<const Vec<D>>> contributions,
                       std::span<Vec<D>> total) {
  for (std::size_t i = range.begin; i < range.end; ++i) {
    Vec<D> a = Vec<D>::Zero();
    for (const auto& c : contributions) a += c[i];
    total[i] = a;
  }
}

#define SPH_INSTANTIATE(D)                                                                       \
  template void verlet_update<D>(IndexRange, double, bool, double, std::span<const Kind>,       \
                                 std::span<const Vec<D>>, std::span<const double>,              \
                                 std::span<const double>, std::span<const Vec<D>>,              \
                                 std::span<Vec<D>>, std::span<Vec<D>>, std::span<Vec<D>>,       \
                                 std::span<double>, std::span<double>);                        \
  template void kdk_open<D>(IndexRange, double, std::span<const Kind>, std::span<const Vec<D>>, \
                            std::span<const double>, std::span<const Vec<D>>, std::span<Vec<D>>, \
                            std::span<Vec<D>>);                                                 \
  template void kdk_close<D>(IndexRange, double, std::span<const Kind>, std::span<const Vec<D>>,\
                             std::span<const double>, std::span<const Vec<D>>, std::span<Vec<D>>); \
  template void sum_accelerations<D>(IndexRange, std::span<const std::span<const Vec<D>>>,      \
                                     std::span<Vec<D>>);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)

}  // namespace sph::engine
