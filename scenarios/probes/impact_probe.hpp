#pragma once
// Probe (an analyzer): a drop impact on a wall. At every sample:
//  - contact: fluid particles whose centre is less than `contact_height` above the wall surface
//    (h + dx/2: a drop resting on this wall rides 0.82 h (3D) to 0.86 h (2D) above it at h/dx = 2,
//    measured on drop-on-wall; half a spacing more absorbs its fluctuation). t = 0 is
//    the first contact.
//  - φ = wetted diameter / d0 (scenarios/probes/contact_line.hpp). It follows the contact line
//    even when the centre of the patch lifts off (a ring contact), where moment-based widths read
//    √3 too wide. φ_extent, the single outermost particle, is written too. φ_max uses φ averaged
//    over 5 samples, so that a rim particle stepping in and out of the contact zone does not set it.
//  - φ_spread: the same sector mean over every fluid particle, whatever its height, from the
//    fluid's lateral centre: the spread diameter a top view sees (a sheet whose edge lifts off the
//    contact zone still counts; so would a detached droplet), while the drop touches the wall. Its
//    maximum is reported beside φ_max.
//  - the wall-viscosity switch (scenarios/updaters/wall_viscosity_switch.hpp changes ν'): the
//    first sample at which the model's ν' is no longer nu_spread.
//  - contact time: when the last fluid particle leaves the contact zone (for at least 0.2 ms);
//    the rebound: centre-of-mass height and vertical speed after lift-off.
//  - energy budget: kinetic, surface (change of the cohesion pair potential, plus σ A0 of the
//    initial sphere/disc), internal (the fluid's compression), the wall's compression, gravity,
//    and dissipated (what the total has lost); and the part of the kinetic energy that is
//    particle-scale noise (engine::velocity_noise).
//  - the fluid's health: the fraction paired closer than dx/2 and the fraction in tension (p < 0).
//  - restitution: the centre of mass's vertical speed at lift-off (the last contact sample; after
//    it only gravity acts) over its speed at the first contact sample.
// Writes phi.csv and, at the paper's instants (0, 2, 4.5, 9.5, 14.8 ms after contact), the
// fluid particles' positions in snapshots/ for plots.
#include <optional>
#include <vector>

#include "contact_line.hpp"
#include "scenarios/scene.hpp"
#include "scenarios/wall_calibration.hpp"

namespace sph::scenarios {

template <int D>
class ImpactProbe final : public Analyzer<D> {
 public:
  struct Config {
    ContactGeometry<D> contact;
    double nu_spread, nu_recoil;                   // m²/s
    double v0;                                     // m/s
    double initial_surface_energy;                 // σ A0, J (per unit depth in 2D)
    enum class Until { End, PhiMax, Liftoff } until = Until::End;  // end the run at t_end, once the
                                                   // contact line has receded for 0.5 ms, or 1 ms after lift-off
  };
  explicit ImpactProbe(const Config& config) : config_(config) {}
  // The summary then reports the calibration beside what the paper's ν' gives.
  void set_wall_calibration(const WallCalibration& calibration) { calibration_ = calibration; }
  void sample(const engine::Simulation<D>& sim) override;
  bool finished(const engine::Simulation<D>& sim) const override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override;
  void load(engine::io::BinaryReader& in) override;

  struct Row {
    double t;  // s since the start of the run
    double phi, phi_extent, phi_spread;
    std::size_t contact;
    double com_height, com_vertical_velocity;
    double kinetic, noise, surface, internal, wall_internal, gravity, dissipated;
    double clumped, tension;  // fractions of the fluid: paired closer than dx/2; with p < 0
    double noise_beyond_linear;  // J, the noise about a local linear fit (engine/diagnostics.hpp)
  };
  const std::vector<Row>& rows() const { return rows_; }
  std::optional<double> contact_start() const { return contact_start_; }
  std::optional<double> liftoff() const { return liftoff_; }

 private:
  Config config_;
  std::optional<WallCalibration> calibration_;
  std::vector<Row> rows_;
  std::optional<double> contact_start_, last_contact_, liftoff_, switched_;
  std::vector<std::pair<double, double>> recent_phi_;  // the last samples' (t, φ), for the running mean
  // switched_: the first sample with ν' switched; contact_start_, last_contact_: samples with contact
  double phi_max_ = 0.0, t_phi_max_ = 0.0, phi_spread_max_ = 0.0, t_phi_spread_max_ = 0.0;
  double initial_total_ = 0.0, initial_cohesion_ = 0.0, lowest_in_contact_ = 1e30;
  std::vector<std::pair<double, std::vector<engine::Vec<D>>>> snapshots_;
  std::size_t next_snapshot_ = 0;
};

extern template class ImpactProbe<2>;
extern template class ImpactProbe<3>;

}  // namespace sph::scenarios
