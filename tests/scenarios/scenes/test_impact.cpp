// Scene impact (scenarios/scenes/impact.cpp): regression values of short, coarse impacts, so that
// any change in the numerics is noticed. These are not physics checks (the resolution is far too
// coarse for that: see README); a change that moves them must say why in the README. History:
// the neighbour-list skin went from 0.5 to 0.3 dx (lists re-ordered: φ_max moved by 5e-12); the
// 3D default h/dx went from 1.3 to 2 (README, "Why h/dx = 2": φ_max 1.4085 → 1.3466, 848 → 547 steps); the
// pair loops went to 8-lane SIMD batches, which sum each particle's neighbours in another order,
// and |x_ij| and 1/|x_ij| now come from a Newton reciprocal square root (kernels/simd.hpp, within
// 1.5 ulp) instead of sqrt and a division: φ_max moved by 3.5e-12 in 2D and 2e-16 in 3D, the
// checksums changed, the step counts did not. δ-SPH (Antuono form, δ = 0.1) became the drop
// scenes' default (docs/fast-impacts.md): a physics change, so every value moved: 2D φ_max
// 1.6313 → 1.6617 (+1.9%), 1691 → 1686 steps; 3D φ_max 1.3466 → 1.3578 (+0.8%), 547 → 546 steps.
// Cohesion became once per pair, summed in fixed point (engine/fixed_point_sum.hpp), and the
// fluid partners of a row were re-ordered (j < i first): rounding only, φ_max moved by 1.6e-11
// in 2D and 2e-16 in 3D, the checksums changed, the step counts did not. Shifting gated on pairs
// (A = 12, 0.7 dx) became the drop scenes' default (docs/fast-impacts.md): a physics change. It
// opens the pairs these coarse runs form (clumped peak 1.6% → 0.32% in 2D, 6.2% → 0.39% in 3D), so
// 2D φ_max 1.6617 → 1.6039 (−3.5%) at 3.55 → 3.10 ms, 1686 → 1690 steps; 3D φ_max 1.3578 → 1.3558
// (−0.15%) at 2.95 → 3.00 ms, 546 → 547 steps. δ-SPH's memory (delta_sph_memory = 10 h/c0: it
// diffuses ρ minus its running mean, docs/fast-impacts.md) became the drop scenes' default: a
// physics change; with it these runs pair no particle at all (clumped peak 0.32% → 0% in 2D, 0.39%
// → 0% in 3D), noise peak 1.9% → 2.4% (2D), 3.3% → 4.3% (3D) of the kinetic energy at contact;
// 2D φ_max 1.6039 → 1.6890 (+5.3%) at 3.10 → 3.55 ms, 1690 → 1695 steps; 3D φ_max 1.3558 →
// 1.3378 (−1.3%) at 3.00 ms, 547 → 548 steps. With delta_sph_memory = 0 both runs give the former
// values and checksums to the bit. The 3D cohesion k was recalibrated under these numerics (× 1.357
// → × 1.421 the continuum k, +4.7%: data/calibrations/, docs/surface-tension.md), which raises σ by as
// much and so lowers the 3D run's Weber number: 3D φ_max 1.3378 → 1.3255 (−0.9%) at 3.00 → 2.85 ms,
// 548 steps as before, noise peak 0.04256 → 0.04261; the 2D values do not move (2D k is not recalibrated).
// The cohesion moved to a cluster pair list (engine/cluster_list.hpp), which sums each particle's
// cohesion in another order, and the rows' fluid partners lost their j < i / j > i split (search
// order now): rounding only. 2D φ_max moved by −5.2e-11 (1.6889925677895 → 1.6889925677374), the
// spread's maximum by −2.6e-10, the noise peaks by 1.5e-13 and 4.2e-13; 3D φ_max not at all, the
// other values by at most 1.7e-15; the checksums changed, the step counts did not. The neighbour
// list dropped its wide segment where the cohesion runs on clusters (Model::needs_wide_list): the
// search's cells follow the narrow radius, so the particles sort in another order and each
// particle's neighbours come in another order: rounding only. 2D φ_max moved by +6.7e-11
// (1.6889925677374 → 1.6889925678044), the spread's maximum by +2.7e-10, the noise peaks by
// 1.4e-13 and 6.2e-13; 3D φ_max not at all, the noise peaks by 5e-16 and 3.5e-15; the checksums
// changed, the step counts did not. |x_ij| and 1/|x_ij| went back to the vector square root and a
// division (correctly rounded; the Newton reciprocal square root was within 1.5 ulp), 20–35%
// faster per stage on today's loops (perf/RESULTS.md): rounding only. 2D φ_max moved by −6.4e-11
// (1.6889925678044 → 1.6889925677406), its time by +1.2e-13 ms, the spread's maximum by −2.7e-10,
// the noise peaks by −1.9e-13 and −5.5e-14; 3D φ_max by −4e-16, the other values by at most
// 2.3e-15; the checksums changed, the step counts did not. The renormalised density gradient
// solves L x = g by the adjugate instead of an LDLT factorisation, and Morris's term and δ-SPH's
// multiply by the reciprocal of their denominators instead of dividing (stages/density_gradient.cpp,
// engine/pair_terms.hpp): rounding only. 2D φ_max moved by +2.6e-12 (1.6889925677406 →
// 1.6889925677432), its time by +1.5e-14 ms, the spread's maximum by +6.4e-12, the noise peaks by
// −2.1e-14 and −2.0e-13; 3D φ_max not at all, the other values by at most 5.4e-16; the checksums
// changed, the step counts did not. The fluid forces became once per pair on the pressure
// kernel's cluster list, summed in fixed point (stages/fluid_forces.hpp): the same terms in
// another order, each rounded once to the sums' resolution: rounding only. 2D φ_max moved by
// +5.0e-11 (1.6889925677432 → 1.6889925677931), its time by −4.6e-14 ms, the spread's maximum by
// +2.3e-10, the noise peaks by +2.7e-13 and +3.3e-13; 3D φ_max by +4e-16, the other values by at
// most 4.5e-16; the checksums changed, the step counts did not.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {
nlohmann::json run_impact(int dim, const char* dx) {
  return sph::test::run_summary(std::string("run impact --dim ") + std::to_string(dim) + " --set dx=" + dx +
                                    " --set t_end=4e-3 --set frame_every=0",
                                "impact");
}
// A coarse run's pinned values: φ_max, its time, the step count, the state's checksum, the
// spread's maximum, and the peaks of the two noise measures (engine/diagnostics.hpp).
struct Pins {
  double phi_max, t_phi_max_ms;
  int steps;
  const char* checksum;
  double phi_spread_max, noise_peak, noise_beyond_linear_peak;
};

void check_pins(const nlohmann::json& s, const Pins& pins) {
  CHECK(s["phi_max"].get<double>() == doctest::Approx(pins.phi_max).epsilon(1e-12));
  CHECK(s["t_phi_max_ms"].get<double>() == doctest::Approx(pins.t_phi_max_ms).epsilon(1e-12));
  CHECK(s["steps"].get<int>() == pins.steps);
  CHECK(s["checksum"].get<std::string>() == pins.checksum);
  CHECK(s["phi_spread_max"].get<double>() == doctest::Approx(pins.phi_spread_max).epsilon(1e-12));
  const auto& impact = s["impact"];
  const double noise = impact["peak_noise_over_contact_kinetic"].get<double>();
  const double beyond_linear = impact["peak_noise_beyond_linear_over_contact_kinetic"].get<double>();
  CHECK(noise == doctest::Approx(pins.noise_peak).epsilon(1e-9));
  CHECK(beyond_linear == doctest::Approx(pins.noise_beyond_linear_peak).epsilon(1e-9));
  // The fit's measure is the smaller on these runs, as one that does not count resolved
  // gradients should be.
  CHECK(beyond_linear < noise);
}
}  // namespace

TEST_CASE("impact regression: 2D, dx = 0.08 mm, 4 ms") {
  check_pins(run_impact(2, "0.08e-3"), {1.688992567793088, 3.5514859005645625, 1695, "f084f9aef901f086",
                                        1.9851197820302635, 0.02400891874962153, 0.021114346621446373});
}

TEST_CASE("impact regression: 3D, dx = 0.2 mm, 4 ms") {
  const auto s = run_impact(3, "0.2e-3");
  check_pins(s, {1.3255089455751623, 2.8473543921388536, 548, "2956746c9efeab0c", 1.4193306467204971,
                 0.04261416433106859, 0.032412707895466436});
  // The spread counts every fluid particle, those in contact included, from a centre that an
  // axisymmetric impact keeps within a spacing of the contact patch's: it cannot fall below φ_max
  // by more than dx/d0 (0.09 here).
  CHECK(s["phi_spread_max"].get<double>() >= s["phi_max"].get<double>() - 0.2e-3 / 2.18e-3);
}

namespace {
// The rebound speed is taken at lift-off: after it only gravity acts on the centre of mass
// (pairwise internal forces cancel), so the speed at the end of the run is lower by g Δt, to the
// sampling interval (0.05 ms, 5e-4 m/s of g Δt) and the wall's last push within its reach. A
// lift-off declared while the drop can still land and push off again breaks it.
void check_free_flight_after_liftoff(const nlohmann::json& s) {
  REQUIRE(!s["contact_time_ms"].is_null());
  const auto& rebound = s["impact"]["rebound"];
  const double g = s["params"]["gravity"].get<double>();
  const double t_liftoff = s["impact"]["contact_started_at_s"].get<double>() + 1e-3 * s["contact_time_ms"].get<double>();
  const double v_liftoff = rebound["com_vertical_velocity_at_liftoff_m_per_s"].get<double>();
  const double v_final = rebound["final_com_vertical_velocity_m_per_s"].get<double>();
  MESSAGE("lift-off at " << s["contact_time_ms"].get<double>() << " ms, " << v_liftoff << " m/s, final " << v_final);
  const double flight = s["sim_time_s"].get<double>() - t_liftoff;
  CHECK(flight > 0.9e-3);
  CHECK(v_liftoff - v_final == doctest::Approx(g * flight).epsilon(0.1));
  CHECK(rebound["restitution"].get<double>() == doctest::Approx(v_liftoff / rebound["com_speed_at_contact_m_per_s"].get<double>()));
}
}  // namespace

TEST_CASE("impact measurements: restitution at lift-off, the wall's compression energy") {
  // A coarse 2D impact run to 1 ms after lift-off (12 ms of contact here, 14 s).
  const auto s = sph::test::run_summary(
      "run impact --dim 2 --set dx=0.08e-3 --set t_end=20e-3 --set run_until=liftoff --set frame_every=0", "impact");
  REQUIRE(!s["contact_time_ms"].is_null());
  const auto& rebound = s["impact"]["rebound"];
  const double v0 = s["params"]["v0"].get<double>(), g = s["params"]["gravity"].get<double>();
  const double t_contact = s["impact"]["contact_started_at_s"].get<double>();
  const double v_contact = rebound["com_speed_at_contact_m_per_s"].get<double>();
  // Falling from rest at v0, the drop cannot arrive faster than free fall makes it; the wall's
  // reach (2h, beyond the contact zone) may have slowed it by a few per mille.
  CHECK(v_contact <= v0 + g * t_contact);
  CHECK(v_contact > 0.99 * v0);
  check_free_flight_after_liftoff(s);
  // The wall's particles store compression energy while the drop presses on them (booked as
  // dissipated before it was counted) and give it back once the drop has left. Not to the last
  // bit: a wall particle whose density (continuity, floored at ρ0) is still above ρ0 when its last
  // fluid partner leaves keeps that density; with the gated shift one does here, 5e-8 of the peak.
  const auto& energy = s["impact"]["energy_J"];
  CHECK(energy["peak_wall_internal"].get<double>() > 1e-3 * energy["kinetic_at_contact"].get<double>());
  CHECK(energy["peak_wall_internal"].get<double>() < 0.2 * energy["kinetic_at_contact"].get<double>());
  CHECK(energy["final_wall_internal"].get<double>() < 1e-6 * energy["peak_wall_internal"].get<double>());
}

TEST_CASE("impact measurements: a drop that leaves the wall briefly and lands again has not lifted off") {
  // The 2D Section 2.1 impact (dx = 0.04 mm, 65 s on one core) leaves the wall at 8.0 ms for
  // 0.7 ms, lands on its base while it still pushes off (its centre of mass speeds up from 0.05 to
  // 0.24 m/s) and leaves for good at 12.6 ms. Lift-off is declared after 1 ms without contact; the
  // former 0.2 ms took the first gap, and the speed after it then rose instead of falling at g.
  const auto s = sph::test::run_summary(
      "run impact --dim 2 --set t_end=20e-3 --set run_until=liftoff --set frame_every=0", "impact");
  check_free_flight_after_liftoff(s);
}
