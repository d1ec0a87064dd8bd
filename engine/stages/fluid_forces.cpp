#include "fluid_forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "engine/cluster_loop.hpp"
#include "engine/pair_terms.hpp"
#include "instantiate.hpp"

namespace sph::engine {

FluidExtremes join(const FluidExtremes& a, const FluidExtremes& b) {
  return {std::max(a.heaviest, b.heaviest),
          std::min(a.lightest_density, b.lightest_density),
          std::max(a.pressure_over_density2, b.pressure_over_density2),
          std::max(a.tension_over_density2, b.tension_over_density2),
          std::max(a.pressure, b.pressure),
          std::max(a.speed, b.speed),
          std::max(a.gradient, b.gradient),
          std::min(a.diffused_lo, b.diffused_lo),
          std::max(a.diffused_hi, b.diffused_hi)};
}

template <int D>
FluidExtremes pack_cluster_fluid_state(IndexRange clusters, const ClusterList& list, std::span<const double> mass,
                                       std::span<const double> density, std::span<const double> pressure_over_density2,
                                       std::span<const double> density_mean, std::span<const double> pressure,
                                       std::span<const double> tension_over_density2, std::span<const Vec<D>> velocity,
                                       std::span<const Vec<D>> gradient, std::span<ClusterFluidState<D>> out) {
  using S = ClusterFluidState<D>;
  FluidExtremes e;
  for (std::size_t c = clusters.begin; c < clusters.end; ++c)
    for (std::size_t l = 0; l < ClusterList::width; ++l) {
      const std::size_t i = list.member[c * ClusterList::width + l];
      auto& row = out[c].row;
      const double diffused = density_mean.empty() ? density[i] : density[i] - density_mean[i];
      row[S::Density][l] = density[i], row[S::PressureOverDensity2][l] = pressure_over_density2[i];
      row[S::DiffusedDensity][l] = diffused, row[S::Volume][l] = mass[i] / density[i];
      for (int d = 0; d < D; ++d) row[S::Velocity + d][l] = velocity[i][d];
      e.heaviest = std::max(e.heaviest, mass[i]), e.lightest_density = std::min(e.lightest_density, density[i]);
      e.pressure_over_density2 = std::max(e.pressure_over_density2, std::abs(pressure_over_density2[i]));
      e.speed = std::max(e.speed, velocity[i].norm());
      e.diffused_lo = std::min(e.diffused_lo, diffused), e.diffused_hi = std::max(e.diffused_hi, diffused);
      if (!pressure.empty()) row[S::Pressure][l] = pressure[i], e.pressure = std::max(e.pressure, std::abs(pressure[i]));
      if (!tension_over_density2.empty())
        row[S::TensionOverDensity2][l] = tension_over_density2[i],
        e.tension_over_density2 = std::max(e.tension_over_density2, std::abs(tension_over_density2[i]));
      if (!gradient.empty()) {
        for (int d = 0; d < D; ++d) row[S::Gradient + d][l] = gradient[i][d];
        e.gradient = std::max(e.gradient, gradient[i].norm());
      }
    }
  return e;
}

template <int D, class Kernel>
void reset_fluid_force_sums(const ClusterList& list, const Kernel& W, const ViscosityModel& viscosity,
                            const ArtificialStress& stress, const TensileControl& control,
                            const DiffusionPart<D>& diffusion, bool density_rate, const FluidExtremes& e,
                            FluidForceSums<D>& sums) {
  if (!(viscosity.eta2 > 0.0)) throw std::invalid_argument("fluid_forces: the viscosity's eta^2 must be > 0");
  const std::size_t slots = list.member.size();
  const double pairs = static_cast<double>(std::max<std::size_t>(list.most_pairs, 1));
  const double G = W.max_abs_dW(), eta = std::sqrt(viscosity.eta2), v_ij = 2.0 * e.speed;
  const double per_mass = pairs * e.heaviest, per_volume = pairs * e.heaviest / e.lightest_density;
  // Per unit partner mass: the viscous term (|F| r |v_ij| r/(r² + η²) ≤ G |v_ij| / (2η)) and the
  // artificial stress (f ≤ W(0)/W(Δp)), then the two pressure forms.
  const double viscous = viscosity.alpha > 0.0
                             ? viscosity.alpha * viscosity.c0 * viscosity.h * v_ij * G / (2.0 * eta * e.lightest_density)
                             : 4.0 * viscosity.nu * v_ij * G / (2.0 * eta * 2.0 * e.lightest_density);
  const double f = stress.epsilon > 0.0 ? W.W(0.0) / stress.reference_W : 0.0;
  const double others = viscous + 2.0 * stress.epsilon * e.tension_over_density2 * f * f * f * f * G;
  sums.acceleration.reset(slots, per_mass * (others + 2.0 * e.pressure_over_density2 * G));
  if (control.enabled) {
    sums.difference_form.reset(slots, per_mass * (others + 2.0 * e.pressure * G / (e.lightest_density * e.lightest_density)));
    sums.concentration.reset(slots, per_volume * W.W(0.0));
  }
  if (density_rate) sums.density_rate.reset(slots, per_mass * G * v_ij);
  if (!diffusion.rate.empty()) {
    if (!(diffusion.model.eta2 > 0.0)) throw std::invalid_argument("fluid_forces: the diffusion's eta^2 must be > 0");
    const double smooth_part = diffusion.renormalised ? e.gradient : diffusion.model.hydrostatic();
    const double psi = std::max(0.0, e.diffused_hi - e.diffused_lo) + smooth_part * W.support();  // 0: no fluid
    sums.diffusion.reset(slots, per_volume * psi * G / (2.0 * std::sqrt(diffusion.model.eta2)));
  }
  sums.nearest.reset(slots);
}

namespace {
// One side's sums over a run of pairs: i's over its partners, or cj's over ci's members.
template <int D>
struct Side {
  BatchVec<D> acceleration, difference_form;
  Batch density_rate = Batch(0.0), diffusion = Batch(0.0), concentration = Batch(0.0);
  Batch nearest = Batch(std::numeric_limits<double>::infinity());
};

template <class F>
void with_flags(F&& f) { f(); }
template <class F, class... Flags>
void with_flags(F&& f, bool flag, Flags... rest) {
  if (flag) with_flags([&](auto... b) { f(std::true_type{}, b...); }, rest...);
  else with_flags([&](auto... b) { f(std::false_type{}, b...); }, rest...);
}

// The pairs of `clusters` for one combination of the forms, chosen at compile time. flatten:
// the frames, the terms and the kernel are inlined into the loop, so a batch stays in registers.
template <DiffusionTerm Form, bool Rate, bool Plain, bool Control, int D, class Kernel>
[[gnu::flatten]] void force_pairs(IndexRange clusters, const ClusterList& list, const Kernel& W,
                                  const ViscosityModel& viscosity, const ArtificialStress& stress,
                                  const DiffusionPart<D>& diffusion, std::span<const ClusterRecord<D>> records,
                                  std::span<const ClusterFluidState<D>> state, FluidForceSums<D>& sums) {
  using S = ClusterFluidState<D>;
  constexpr std::size_t width = ClusterList::width;
  const double stress_scale = -stress.epsilon;  // R = ε |min(p, 0)|/ρ² = −ε min(p, 0)/ρ²
  auto& acceleration_part = sums.acceleration.local();
  auto& nearest_part = sums.nearest.local();
  // This thread's parts of the sums the forms use (only those were reset).
  typename FixedPointSum<D>::Part* difference_part = nullptr;
  typename FixedPointSum<1>::Part *rate_part = nullptr, *diffusion_part = nullptr, *concentration_part = nullptr;
  if constexpr (Control) difference_part = &sums.difference_form.local(), concentration_part = &sums.concentration.local();
  if constexpr (Rate) rate_part = &sums.density_rate.local();
  if constexpr (Form != DiffusionTerm::Off) diffusion_part = &sums.diffusion.local();
  // The pair's term for i per unit partner mass, odd (t_ji = −t_ij): viscosity, and the
  // artificial stress where it is on.
  const auto other_terms = [&](const ClusterPairs<D>& p, const S& own, const S& other, std::size_t a,
                               const BatchVec<D>& vij, const Batch& F) {
    const double rho_i = own.row[S::Density][a];
    const Batch rho_j(other.row[S::Density].data(), stdx::element_aligned);
    const auto morris = [&] {
      return morris_viscosity_term(Batch(1.0), viscosity.nu, F, p.r2, rho_i, rho_j, viscosity.eta2) * vij;
    };
    if constexpr (Plain) {
      return morris();
    } else {
      BatchVec<D> t;
      if (stress.epsilon > 0) {
        const Batch f = W.W(p.r) / stress.reference_W, f4 = (f * f) * (f * f);
        t += pressure_term(Batch(1.0), stress_scale * own.row[S::TensionOverDensity2][a] * f4,
                           stress_scale * Batch(other.row[S::TensionOverDensity2].data(), stdx::element_aligned) * f4, F) *
             p.xij;
      }
      if (viscosity.alpha > 0) {
        t += artificial_viscosity_term(Batch(1.0), viscosity.alpha, viscosity.c0, viscosity.h, vij.dot(p.xij), p.r2,
                                       rho_i, rho_j, viscosity.eta2, F) *
             p.xij;
        return t;
      }
      t += morris();
      return t;
    }
  };
  for (std::size_t ci = clusters.begin; ci < clusters.end; ++ci) {
    std::array<Side<D>, width> to_i{};
    Side<D> to_j{};
    const S& own = state[ci];
    cluster_frames<D>(
        ci, list, records, W.support(),
        [&](std::size_t a, std::uint32_t cj, const ClusterPairs<D>& p) {
          const S& other = state[cj];
          const auto row = [&](std::size_t r) { return Batch(other.row[r].data(), stdx::element_aligned); };
          const Batch F = gradient_factor(W, p), mass_i(p.mass_i);
          BatchVec<D> vij;
          for (int d = 0; d < D; ++d) vij[d] = own.row[S::Velocity + d][a] - row(S::Velocity + d);
          const BatchVec<D> others = other_terms(p, own, other, a, vij, F);
          const BatchVec<D> odd =  // eq. 2's sum form, + the others
              pressure_term(Batch(1.0), own.row[S::PressureOverDensity2][a], row(S::PressureOverDensity2), F) * p.xij +
              others;
          Side<D>& side_i = to_i[a];
          accumulate(side_i.acceleration, p.inside, p.mass_j * odd);
          accumulate(to_j.acceleration, p.inside, -mass_i * odd);
          if constexpr (Control) {
            const double rho_i = own.row[S::Density][a];
            const BatchVec<D> even =  // −(p_j − p_i)/(ρ_i ρ_j) F x_ij
                (-(row(S::Pressure) - own.row[S::Pressure][a]) / (rho_i * row(S::Density)) * F) * p.xij;
            accumulate(side_i.difference_form, p.inside, p.mass_j * (even + others));
            accumulate(to_j.difference_form, p.inside, mass_i * (even - others));
            const Batch w = W.W(p.r);
            accumulate(side_i.concentration, p.inside, row(S::Volume) * w);
            accumulate(to_j.concentration, p.inside, own.row[S::Volume][a] * w);
          }
          if constexpr (Rate) {  // eq. 1: m_j F v_ij · x_ij, even
            const Batch t = F * vij.dot(p.xij);
            accumulate(side_i.density_rate, p.inside, p.mass_j * t);
            accumulate(to_j.density_rate, p.inside, mass_i * t);
          }
          if constexpr (Form != DiffusionTerm::Off) {  // δ-SPH, per unit partner volume, odd
            BatchVec<D> gradient_sum;  // ⟨∇ρ⟩_i + ⟨∇ρ⟩_j
            if constexpr (Form == DiffusionTerm::Antuono)
              for (int d = 0; d < D; ++d) gradient_sum[d] = own.row[S::Gradient + d][a] + row(S::Gradient + d);
            const Batch t = diffusion_pair_term<Form, D>(diffusion.model, row(S::DiffusedDensity),
                                                         own.row[S::DiffusedDensity][a], gradient_sum, p.xij, F, p.r2);
            accumulate(side_i.diffusion, p.inside, row(S::Volume) * t);
            accumulate(to_j.diffusion, p.inside, -own.row[S::Volume][a] * t);
          }
          kernels::masked_min(side_i.nearest, p.inside, p.r);
          kernels::masked_min(to_j.nearest, p.inside, p.r);
        },
        [&](std::uint32_t cj) {
          const std::size_t first = cj * width;
          sums.acceleration.add_lanes(acceleration_part, first, to_j.acceleration);
          if constexpr (Control) {
            sums.difference_form.add_lanes(*difference_part, first, to_j.difference_form);
            sums.concentration.add_lanes(*concentration_part, first, BatchVec<1>(to_j.concentration));
          }
          if constexpr (Rate) sums.density_rate.add_lanes(*rate_part, first, BatchVec<1>(to_j.density_rate));
          if constexpr (Form != DiffusionTerm::Off) sums.diffusion.add_lanes(*diffusion_part, first, BatchVec<1>(to_j.diffusion));
          sums.nearest.fold_lanes(nearest_part, first, to_j.nearest);
          to_j = Side<D>{};
        });
    for (std::size_t a = 0; a < list.count[ci]; ++a) {
      const std::size_t slot = ci * width + a;
      const Side<D>& side = to_i[a];
      sums.acceleration.add(acceleration_part, slot, lane_sum(side.acceleration));
      if constexpr (Control) {
        sums.difference_form.add(*difference_part, slot, lane_sum(side.difference_form));
        sums.concentration.add(*concentration_part, slot, Vec<1>(lane_sum(side.concentration)));
      }
      if constexpr (Rate) sums.density_rate.add(*rate_part, slot, Vec<1>(lane_sum(side.density_rate)));
      if constexpr (Form != DiffusionTerm::Off) sums.diffusion.add(*diffusion_part, slot, Vec<1>(lane_sum(side.diffusion)));
      sums.nearest.fold(nearest_part, slot, stdx::hmin(side.nearest));
    }
  }
}
}  // namespace

template <int D, class Kernel>
void fluid_forces(IndexRange clusters, const ClusterList& list, const Kernel& W, const ViscosityModel& viscosity,
                  const ArtificialStress& stress, const TensileControl& control, const DiffusionPart<D>& diffusion,
                  bool density_rate, std::span<const ClusterRecord<D>> records,
                  std::span<const ClusterFluidState<D>> state, FluidForceSums<D>& sums) {
  // `Plain` (Morris's viscosity, no artificial stress: every drop scene) leaves the other
  // branches out of the loop at compile time, as the forms, the control and the rate are.
  const bool plain = !(stress.epsilon > 0) && !(viscosity.alpha > 0);
  with_diffusion_form(diffusion, [&](auto form) {
    with_flags([&](auto rate, auto plain_terms, auto controlled) {
      force_pairs<decltype(form)::value, decltype(rate)::value, decltype(plain_terms)::value, decltype(controlled)::value>(
          clusters, list, W, viscosity, stress, diffusion, records, state, sums);
    }, density_rate, plain, control.enabled);
  });
}

template <int D, class Kernel>
void collect_fluid_forces(IndexRange clusters, const ClusterList& list, const NeighbourList& neighbours,
                          const Kernel& W, const TensileControl& control, const DiffusionPart<D>& diffusion,
                          std::span<const ClusterFluidState<D>> state, const FluidForceSums<D>& sums,
                          std::span<Vec<D>> acceleration, std::span<double> nearest_fluid_partner,
                          std::span<double> density_rate) {
  using S = ClusterFluidState<D>;
  for (std::size_t c = clusters.begin; c < clusters.end; ++c)
    for (std::size_t l = 0; l < list.count[c]; ++l) {
      const std::size_t slot = c * ClusterList::width + l, i = list.member[slot];
      acceleration[i] = sums.acceleration.total(slot);
      if (control.enabled && state[c].row[S::Pressure][l] < 0.0) {
        const double concentration = sums.concentration.total(slot)[0] + state[c].row[S::Volume][l] * W.W(0.0);  // C_i
        if (concentration >= control.interior || !neighbours.of(i, Segment::WallNear).empty())
          acceleration[i] = sums.difference_form.total(slot);
      }
      nearest_fluid_partner[i] = sums.nearest.smallest(slot);
      if (!density_rate.empty()) density_rate[i] = sums.density_rate.total(slot)[0];
      if (!diffusion.rate.empty()) diffusion.rate[i] = diffusion.model.scale() * sums.diffusion.total(slot)[0];
    }
}

#define SPH_INSTANTIATE(D, K)                                                                                    \
  template void reset_fluid_force_sums<D, K>(const ClusterList&, const K&, const ViscosityModel&,               \
                                             const ArtificialStress&, const TensileControl&,                    \
                                             const DiffusionPart<D>&, bool, const FluidExtremes&,               \
                                             FluidForceSums<D>&);                                              \
  template void fluid_forces<D, K>(IndexRange, const ClusterList&, const K&, const ViscosityModel&,             \
                                   const ArtificialStress&, const TensileControl&, const DiffusionPart<D>&,     \
                                   bool, std::span<const ClusterRecord<D>>, std::span<const ClusterFluidState<D>>, \
                                   FluidForceSums<D>&);                                                        \
  template void collect_fluid_forces<D, K>(IndexRange, const ClusterList&, const NeighbourList&, const K&,      \
                                           const TensileControl&, const DiffusionPart<D>&,                      \
                                           std::span<const ClusterFluidState<D>>, const FluidForceSums<D>&,     \
                                           std::span<Vec<D>>, std::span<double>, std::span<double>);
SPH_FOR_EACH_PRESSURE_KERNEL(SPH_INSTANTIATE)
#undef SPH_INSTANTIATE

#define SPH_INSTANTIATE(D)                                                                                       \
  template FluidExtremes pack_cluster_fluid_state<D>(                                                           \
      IndexRange, const ClusterList&, std::span<const double>, std::span<const double>, std::span<const double>, \
      std::span<const double>, std::span<const double>, std::span<const double>, std::span<const Vec<D>>,       \
      std::span<const Vec<D>>, std::span<ClusterFluidState<D>>);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)

}  // namespace sph::engine
