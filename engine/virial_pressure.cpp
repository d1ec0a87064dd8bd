#include "virial_pressure.hpp"

#include <stdexcept>

#include "kernels/cubic_spline.hpp"
#include "pair_loop.hpp"
#include "pair_terms.hpp"
#include "parallel.hpp"

namespace sph::engine {

template <int D>
void virial_pressure(const Simulation<D>& sim, std::span<double> out) {
  const auto& p = sim.particles();
  const Model& m = sim.model();
  const auto& list = sim.neighbours();
  if (m.cohesion && !m.needs_wide_list())
    throw std::logic_error("virial_pressure: the cohesion's pairs need the neighbour list's wide segment (set tension_diagnostics = true)");
  const std::span<const Vec<D>> x(p.position);
  auto fluid = [&](std::size_t i) { return p.kind[i] == Kind::Fluid; };
  const auto& p_over_rho2 = sim.derivatives().pressure_over_density2;
  const kernels::CubicSpline<D> W_tension(m.tension_h > 0 ? m.tension_h : m.h);
  // Both sums accumulate Σ_j (coefficient of x_ij in F_ij / m_i) r², the pair virial over m_i.
  kernels::with_kernel<D>(m.pressure_kernel, m.h, [&](auto W) {
    for_blocks(p.size(), [&](IndexRange range) {
      gather_pairs<D>(
          range, list, Segment::FluidNear, W.support(), x, fluid,
          [&](const Pairs<D>& pairs) {
            return pressure_term(pairs.gather(p.mass), p_over_rho2[pairs.i], pairs.gather(p_over_rho2),
                                 gradient_factor(W, pairs)) * pairs.r2;
          },
          [&](std::size_t i, double s) { out[i] = s; });
      if (m.cohesion)
        gather_pairs<D>(
            range, list, Segment::FluidWide, W_tension.support(), x, fluid,
            [&](const Pairs<D>& pairs) {
              return cohesion_term(pairs.gather(p.mass), m.cohesion_k, gradient_factor(W_tension, pairs)) *
                     pairs.r2;
            },
            [&](std::size_t i, double s) { out[i] += s; });
      for (std::size_t i = range.begin; i < range.end; ++i)
        out[i] = fluid(i) ? p.density[i] / D * (p.velocity[i].squaredNorm() + 0.5 * out[i]) : 0.0;
    });
  });
}

template void virial_pressure<2>(const Simulation<2>&, std::span<double>);
template void virial_pressure<3>(const Simulation<3>&, std::span<double>);

}  // namespace sph::engine
