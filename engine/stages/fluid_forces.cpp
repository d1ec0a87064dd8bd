#include "fluid_forces.hpp"

#include <tuple>
#include <type_traits>

#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"
#include "instantiate.hpp"

namespace sph::engine {

template <int D, class Kernel>
void fluid_forces(IndexRange range, const NeighbourList& list, const Kernel& W,
                  const ViscosityModel& viscosity, const ArtificialStress& stress, const TensileControl& control,
                  std::span<const Kind> kind, std::span<const PairState> state, std::span<const PairMotion<D>> motion,
                  std::span<const double> pressure, std::span<const double> tension_over_density2,
                  const DiffusionPart<D>& diffusion, std::span<Vec<D>> acceleration,
                  std::span<double> nearest_fluid_partner, std::span<double> density_rate) {
  const auto density = [&](std::size_t i) { return state[i][D + 1]; };
  const double stress_scale = -stress.epsilon;  // R = ε |min(p, 0)|/ρ² = −ε min(p, 0)/ρ²
  const auto fluid = [&](std::size_t i) { return kind[i] == Kind::Fluid; };
  // j's velocity and ⟨∇ρ⟩ from its PairMotion record; i's as vectors.
  struct Motion {
    BatchVec<D> velocity_j, gradient_j;
    Vec<D> velocity_i, gradient_i;
  };
  const auto motion_of = [&](const Pairs<D>& p) {
    const auto fields = p.gather(motion);
    Motion m;
    for (int d = 0; d < D; ++d) {
      const auto f = static_cast<std::size_t>(d);
      m.velocity_j[d] = fields[f], m.gradient_j[d] = fields[f + D];
      m.velocity_i[d] = motion[p.i][f], m.gradient_i[d] = motion[p.i][f + D];
    }
    return m;
  };
  // Everything but the pressure: viscosity, and the artificial stress where it is on. `Plain`
  // (Morris's viscosity, no artificial stress: every drop scene) leaves the other branches out of
  // the loop at compile time: tested per batch, they cost the dam break's force loop 12%.
  const bool plain = !(stress.epsilon > 0) && !(viscosity.alpha > 0);
  const auto other_terms = [&]<bool Plain>(std::bool_constant<Plain>, const Pairs<D>& p, const BatchVec<D>& vij,
                                           const Batch& F, const Batch& mass_j, const Batch& density_j) {
    const std::size_t i = p.i;
    const auto morris = [&] {
      return morris_viscosity_term(mass_j, viscosity.nu, F, p.r2, density(i), density_j, viscosity.eta2) * vij;
    };
    if constexpr (Plain) {
      return morris();  // returned as it is: a zero vector to add it to costs D additions a batch
    } else {
      BatchVec<D> a;
      if (stress.epsilon > 0) {
        const Batch f = W.W(p.r) / stress.reference_W, f2 = f * f;
        a += pressure_term(mass_j, stress_scale * tension_over_density2[i] * f2 * f2,
                           stress_scale * p.gather(tension_over_density2) * f2 * f2, F) * p.xij;
      }
      if (viscosity.alpha > 0) {
        a += artificial_viscosity_term(mass_j, viscosity.alpha, viscosity.c0, viscosity.h, vij.dot(p.xij), p.r2,
                                       density(i), density_j, viscosity.eta2, F) * p.xij;
        return a;
      }
      a += morris();
      return a;
    }
  };
  const auto sum_form = [&](const Pairs<D>& p, const Batch& F, const Batch& mass_j) {  // eq. 2
    return pressure_term(mass_j, state[p.i][D + 2], p.pressure_over_density2_j, F) * p.xij;
  };
  // Eq. 1 over the fluid pairs, m_j F v_ij · x_ij, where the density rate is asked for (Verlet):
  // a one-part tuple appended to the contributions, or an empty one.
  const auto rate_term = [&]<bool Rate>(std::bool_constant<Rate>, const Batch& F, const Batch& mass_j,
                                        const BatchVec<D>& vij, const Pairs<D>& p) {
    if constexpr (Rate) return std::tuple{mass_j * F * vij.dot(p.xij)};
    else return std::tuple<>{};
  };
  // The two pressure forms below, each with the density rate and δ-SPH's term (or none) appended
  // to its contributions, in that order; the diffusion form, the rate and `plain` chosen at
  // compile time.
  const auto with_flag = [](bool flag, auto f) {
    if (flag) f(std::true_type{});
    else f(std::false_type{});
  };
  with_diffusion_form(diffusion, [&](auto form) {
  with_flag(!density_rate.empty(), [&](auto rate) {
  with_flag(plain, [&](auto plain_terms) {
    constexpr DiffusionTerm Form = decltype(form)::value;
    constexpr bool Rate = decltype(rate)::value;
    if (!control.enabled) {
      gather_pairs<D>(
          range, list, Segment::FluidNear, W.support(), state, fluid,
          [&](const Pairs<D>& p) {
            const Batch F = gradient_factor(W, p), mass_j = p.mass_j, density_j = p.density_j;
            const Motion m = motion_of(p);
            const BatchVec<D> vij = BatchVec<D>(m.velocity_i) - m.velocity_j;
            BatchVec<D> a = sum_form(p, F, mass_j);
            a += other_terms(plain_terms, p, vij, F, mass_j, density_j);
            return std::tuple_cat(std::tuple{a, Smallest{p.r}}, rate_term(rate, F, mass_j, vij, p),
                                  diffusion_term<Form>(p, diffusion, F, state[p.i][D + 3],
                                                       m.gradient_j, m.gradient_i));
          },
          [&](std::size_t i, const auto& sums) {
            acceleration[i] = std::get<0>(sums);
            nearest_fluid_partner[i] = std::get<1>(sums);
            if constexpr (Rate) density_rate[i] = std::get<2>(sums);
            store_diffusion<Form>(diffusion, i, sums);
          });
      return;
    }
    // Both pressure forms and C_i, the form chosen per particle once its sums are known.
    gather_pairs<D>(
        range, list, Segment::FluidNear, W.support(), state, fluid,
        [&](const Pairs<D>& p) {
          const std::size_t i = p.i;
          const Batch F = gradient_factor(W, p), mass_j = p.mass_j, density_j = p.density_j;
          const Motion m = motion_of(p);
          const BatchVec<D> difference =
              (-mass_j * (p.gather(pressure) - pressure[i]) / (density(i) * density_j) * F) * p.xij;
          const BatchVec<D> vij = BatchVec<D>(m.velocity_i) - m.velocity_j;
          return std::tuple_cat(std::tuple{other_terms(plain_terms, p, vij, F, mass_j, density_j), sum_form(p, F, mass_j), difference,
                                           p.volume_j * W.W(p.r), Smallest{p.r}},
                                rate_term(rate, F, mass_j, vij, p),
                                diffusion_term<Form>(p, diffusion, F, state[i][D + 3],
                                                     m.gradient_j, m.gradient_i));
        },
        [&](std::size_t i, const auto& sums) {
          const auto& [others, sum, difference] = std::tie(std::get<0>(sums), std::get<1>(sums), std::get<2>(sums));
          nearest_fluid_partner[i] = std::get<4>(sums);
          const double concentration = std::get<3>(sums) + state[i][D] / density(i) * W.W(0.0);  // C_i
          const bool inside = concentration >= control.interior || !list.of(i, Segment::WallNear).empty();
          acceleration[i] = others + (pressure[i] < 0.0 && inside ? difference : sum);
          if constexpr (Rate) density_rate[i] = std::get<5>(sums);
          store_diffusion<Form>(diffusion, i, sums);
        });
  }); }); });
}

#define SPH_INSTANTIATE(D, K)                                                                    \
  template void fluid_forces<D, K>(IndexRange, const NeighbourList&, const K&,                  \
                                   const ViscosityModel&, const ArtificialStress&,              \
                                   const TensileControl&, std::span<const Kind>,                 \
                                   std::span<const PairState>, std::span<const PairMotion<D>>,   \
                                   std::span<const double>, std::span<const double>,            \
                                   const DiffusionPart<D>&, std::span<Vec<D>>, std::span<double>,  \
                                   std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)

}  // namespace sph::engine
