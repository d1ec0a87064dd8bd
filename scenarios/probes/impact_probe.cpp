#include "impact_probe.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/diagnostics.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"

namespace sph::scenarios {

namespace {
constexpr std::array<double, 5> paper_instants{0.0, 2e-3, 4.5e-3, 9.5e-3, 14.8e-3};  // s after contact
// s without contact before lift-off is declared: a 2D drop leaves the wall for 0.5-0.9 ms and
// lands again on its base while it still pushes off (its centre of mass speeds up from 0.05 to
// 0.24 m/s after the gap), which 0.2 ms took for the lift-off.
constexpr double liftoff_confirmation = 1e-3;
}  // namespace

template <int D>
void ImpactProbe<D>::sample(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  const double t = sim.time();
  const ContactLine line = contact_line<D>(p, config_.contact, config_.contact.contact_height);
  const std::size_t contact = line.count;
  const double phi = line.phi, phi_extent = line.phi_extent;
  lowest_in_contact_ = std::min(lowest_in_contact_, line.lowest_height);
  const double phi_spread =
      contact > 0 ? contact_line<D>(p, config_.contact, std::numeric_limits<double>::infinity()).phi : 0.0;
  if (phi_spread > phi_spread_max_) phi_spread_max_ = phi_spread, t_phi_spread_max_ = t;
  // The running mean over the last 5 samples belongs to the middle sample's time.
  recent_phi_.emplace_back(t, phi);
  if (recent_phi_.size() > 5) recent_phi_.erase(recent_phi_.begin());
  double smooth_phi = 0.0;
  for (const auto& [time, value] : recent_phi_) smooth_phi += value / recent_phi_.size();
  const double smooth_t = recent_phi_[recent_phi_.size() / 2].first;

  const engine::Energy e = engine::energy(sim);
  if (rows_.empty()) initial_total_ = e.total(), initial_cohesion_ = e.cohesion;
  const engine::Vec<D> com = engine::fluid_centre_of_mass(p);
  const engine::Vec<D> com_velocity = engine::fluid_momentum(p) / engine::fluid_mass(p);
  const engine::VelocityNoise noise = engine::velocity_noise(sim);
  rows_.push_back({t, phi, phi_extent, phi_spread, contact, com[D - 1] - config_.contact.wall_surface, com_velocity[D - 1],
                   e.kinetic, noise.about_mean,
                   e.cohesion - initial_cohesion_ + config_.initial_surface_energy, e.internal, e.wall_internal,
                   e.gravity, initial_total_ - e.total(), engine::clumped_fraction(sim), engine::tension_fraction(sim),
                   noise.beyond_linear});

  if (contact > 0) {
    if (!contact_start_) contact_start_ = t;
    last_contact_ = t;
    if (smooth_phi > phi_max_) phi_max_ = smooth_phi, t_phi_max_ = smooth_t;
  } else if (contact_start_ && !liftoff_ && t - *last_contact_ >= liftoff_confirmation) {
    liftoff_ = *last_contact_;
  }
  if (!switched_ && sim.model().wall_viscosity != config_.nu_spread) switched_ = t;
  if (contact_start_ && next_snapshot_ < paper_instants.size() &&
      t - *contact_start_ >= paper_instants[next_snapshot_] - 1e-12) {
    std::vector<engine::Vec<D>> fluid;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == engine::Kind::Fluid) fluid.push_back(p.position[i]);
    snapshots_.emplace_back(paper_instants[next_snapshot_], std::move(fluid));
    ++next_snapshot_;
  }
}

template <int D>
void ImpactProbe<D>::save(engine::io::BinaryWriter& out) const {
  out.put(rows_), out.put(contact_start_), out.put(last_contact_), out.put(liftoff_), out.put(switched_);
  out.put(recent_phi_), out.put(phi_max_), out.put(t_phi_max_), out.put(initial_total_), out.put(initial_cohesion_);
  out.put(lowest_in_contact_), out.put(snapshots_), out.put(next_snapshot_);
  out.put(phi_spread_max_), out.put(t_phi_spread_max_);
}

template <int D>
void ImpactProbe<D>::load(engine::io::BinaryReader& in) {
  in.get(rows_), in.get(contact_start_), in.get(last_contact_), in.get(liftoff_), in.get(switched_);
  in.get(recent_phi_), in.get(phi_max_), in.get(t_phi_max_), in.get(initial_total_), in.get(initial_cohesion_);
  in.get(lowest_in_contact_), in.get(snapshots_), in.get(next_snapshot_);
  in.get(phi_spread_max_), in.get(t_phi_spread_max_);
}

template <int D>
bool ImpactProbe<D>::finished(const engine::Simulation<D>& sim) const {
  using Until = typename Config::Until;
  if (config_.until == Until::PhiMax) return switched_ && sim.time() - *switched_ >= 0.5e-3;
  if (config_.until == Until::Liftoff) return liftoff_ && sim.time() - *liftoff_ >= 1e-3;
  return false;
}

template <int D>
void ImpactProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  const double t0 = contact_start_.value_or(0.0);
  engine::io::CsvTable table({"t_ms", "phi", "phi_extent", "phi_spread", "contact_particles", "com_height_m",
                              "com_vz_m_per_s", "kinetic_J", "noise_J", "surface_J", "internal_J", "wall_internal_J",
                              "gravity_J", "dissipated_J", "clumped_fraction", "tension_fraction",
                              "noise_beyond_linear_J"});
  for (const auto& r : rows_)
    table.add_row({1e3 * (r.t - t0), r.phi, r.phi_extent, r.phi_spread, static_cast<double>(r.contact), r.com_height,
                   r.com_vertical_velocity, r.kinetic, r.noise, r.surface, r.internal, r.wall_internal, r.gravity,
                   r.dissipated, r.clumped, r.tension, r.noise_beyond_linear});
  table.write(out / "phi.csv");

  std::filesystem::create_directories(out / "snapshots");
  for (const auto& [instant, points] : snapshots_) {
    std::string text = D == 2 ? "x_m,z_m\n" : "x_m,y_m,z_m\n";
    for (const auto& x : points) {
      for (int d = 0; d < D; ++d) text += fmt::format("{}{:.6e}", d ? "," : "", x[d]);
      text += "\n";
    }
    engine::io::write_atomically(out / "snapshots" / fmt::format("t_{:05.2f}ms.csv", 1e3 * instant), text);
  }

  const auto ms = [&](std::optional<double> t) -> nlohmann::json {
    return t ? nlohmann::json(1e3 * (*t - t0)) : nlohmann::json(nullptr);
  };
  summary["phi_max"] = phi_max_;
  summary["t_phi_max_ms"] = contact_start_ ? nlohmann::json(1e3 * (t_phi_max_ - t0)) : nlohmann::json(nullptr);
  summary["contact_time_ms"] = ms(liftoff_);
  summary["phi_spread_max"] = phi_spread_max_;
  summary["t_phi_spread_max_ms"] = ms(contact_start_ ? std::optional<double>(t_phi_spread_max_) : std::nullopt);
  nlohmann::json impact = {
      {"contact_started_at_s", contact_start_ ? nlohmann::json(*contact_start_) : nlohmann::json(nullptr)},
      {"contact_height_m", config_.contact.contact_height},
      {"lowest_fluid_height_in_contact_m", contact_start_ ? nlohmann::json(lowest_in_contact_) : nlohmann::json(nullptr)},
      {"wall_viscosity_spreading_m2_per_s", config_.nu_spread},
      {"wall_viscosity_recoil_m2_per_s", config_.nu_recoil},
      {"wall_viscosity_switch_ms", ms(switched_)},
      {"paper", {{"phi_max", 1.30}, {"t_phi_max_ms", 4.5}, {"contact_time_ms", 14.8}}},
  };
  impact["paper_wall_viscosity_m2_per_s"] = paper_nu_wall;
  if (calibration_)
    impact["wall_viscosity_calibration"] = {
        {"nu_wall_m2_per_s", calibration_->nu_wall}, {"target_phi_max", calibration_->target},
        {"phi_max_at_calibration", calibration_->phi_max},
        {"phi_max_with_paper_nu_wall", calibration_->phi_max_with_paper_nu},
        {"note", "sphdrop's wall needs a larger nu' than the paper's to match the experiment's phi_max; "
                 "these are the values measured when it was calibrated (scenarios/wall_viscosity_calibration.csv)"}};
  const auto row_at = [&](double t) -> const Row& {
    return *std::find_if(rows_.begin(), rows_.end(), [&](const Row& r) { return r.t >= t; });
  };
  if (liftoff_ && !rows_.empty()) {
    const Row& last = rows_.back();
    const double v_contact = -row_at(*contact_start_).com_vertical_velocity;
    const double v_liftoff = row_at(*liftoff_).com_vertical_velocity;
    impact["rebound"] = {{"final_com_height_m", last.com_height},
                         {"final_com_vertical_velocity_m_per_s", last.com_vertical_velocity},
                         {"com_speed_at_contact_m_per_s", v_contact},
                         {"com_vertical_velocity_at_liftoff_m_per_s", v_liftoff},
                         {"restitution", v_liftoff / v_contact}};
  }
  if (!rows_.empty()) {
    const Row& first = rows_.front();
    const Row& last = rows_.back();
    double peak_clumped = 0.0, peak_noise = 0.0, peak_noise_beyond_linear = 0.0, peak_wall = 0.0;
    for (const Row& r : rows_)
      peak_clumped = std::max(peak_clumped, r.clumped), peak_noise = std::max(peak_noise, r.noise),
      peak_noise_beyond_linear = std::max(peak_noise_beyond_linear, r.noise_beyond_linear),
      peak_wall = std::max(peak_wall, r.wall_internal);
    const double contact_kinetic = contact_start_ ? row_at(*contact_start_).kinetic : first.kinetic;
    impact["energy_J"] = {{"initial_kinetic", first.kinetic}, {"kinetic_at_contact", contact_kinetic},
                          {"final_kinetic", last.kinetic}, {"final_surface", last.surface},
                          {"final_internal", last.internal}, {"final_wall_internal", last.wall_internal},
                          {"peak_wall_internal", peak_wall}, {"final_dissipated", last.dissipated},
                          {"peak_noise", peak_noise}, {"peak_noise_beyond_linear", peak_noise_beyond_linear}};
    impact["peak_noise_over_contact_kinetic"] = contact_kinetic > 0 ? peak_noise / contact_kinetic : 0.0;
    impact["peak_noise_beyond_linear_over_contact_kinetic"] =
        contact_kinetic > 0 ? peak_noise_beyond_linear / contact_kinetic : 0.0;
    impact["peak_clumped_fraction"] = peak_clumped;
  }
  summary["impact"] = impact;
}

template class ImpactProbe<2>;
template class ImpactProbe<3>;

}  // namespace sph::scenarios
