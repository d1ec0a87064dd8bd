#include "laplace_probe.hpp"

#include <algorithm>

#include <spdlog/fmt/fmt.h>

#include "engine/io/csv.hpp"
#include "engine/virial_pressure.hpp"

namespace sph::scenarios {

template <int D>
void LaplaceProbe<D>::sample(const engine::Simulation<D>& sim) {
  if (sim.steps() == 0) return;  // no force pass yet: p/ρ² is not there for the virial
  const auto& p = sim.particles();
  virial_.resize(p.size());
  engine::virial_pressure<D>(sim, virial_);
  const std::size_t n = drops_.size();
  std::vector<double> virial(n, 0.0), local(n, 0.0), count(n, 0.0);
  const bool settled = sim.time() >= settle_time_;
  if (profile_.empty())
    for (const auto& drop : drops_) profile_.emplace_back(3 * profile_bins(drop), 0.0);
  double max_speed = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    max_speed = std::max(max_speed, p.velocity[i].norm());
    for (std::size_t d = 0; d < n; ++d) {
      const auto& drop = drops_[d];
      if (p.id[i] < drop.first_id || p.id[i] >= drop.end_id) continue;
      const double rho_t = p.tension_density[i];
      const double local_i = p.pressure[i] - k_ * rho_t * rho_t;  // P = p + p̃, p̃ = −k ρ̃² (eq. 5)
      const double r = (p.position[i] - drop.centre).norm();
      if (r < std::max(drop.radius - 2.0 * tension_h_, drop.radius / 3.0))
        virial[d] += virial_[i], local[d] += local_i, count[d] += 1.0;
      const auto bin = static_cast<std::size_t>(r / profile_bin());
      if (settled && bin < profile_bins(drop)) {
        double* shell = &profile_[d][3 * bin];
        shell[0] += virial_[i], shell[1] += local_i, shell[2] += 1.0;
      }
    }
  }
  for (std::size_t d = 0; d < n; ++d) {
    virial[d] = count[d] > 0 ? virial[d] / count[d] : 0.0;
    local[d] = count[d] > 0 ? local[d] / count[d] : 0.0;
  }
  jumps_.push_back(virial);
  local_jumps_.push_back(local);
  max_speed_.push_back(max_speed);
  t_.push_back(sim.time());
}

template <int D>
typename LaplaceProbe<D>::Result LaplaceProbe<D>::result() const {
  Result r;
  const std::size_t n = drops_.size();
  std::vector<double> virial(n, 0.0), local(n, 0.0);
  double samples = 0.0;
  r.max_speed = 0.0;
  for (std::size_t s = 0; s < t_.size(); ++s) {
    if (t_[s] < settle_time_) continue;
    for (std::size_t d = 0; d < n; ++d) virial[d] += jumps_[s][d], local[d] += local_jumps_[s][d];
    r.max_speed = std::max(r.max_speed, max_speed_[s]);
    samples += 1.0;
  }
  for (std::size_t d = 0; d < n; ++d) {
    r.inverse_radius.push_back(1.0 / drops_[d].radius);
    r.pressure_jump.push_back(samples > 0 ? virial[d] / samples : 0.0);
    r.local_pressure_jump.push_back(samples > 0 ? local[d] / samples : 0.0);
  }
  r.fit = fit_line(r.inverse_radius, r.pressure_jump);
  r.local_fit = fit_line(r.inverse_radius, r.local_pressure_jump);
  r.sigma_effective = r.fit.slope / (D - 1);
  r.sigma_effective_local = r.local_fit.slope / (D - 1);
  r.capillary_number = mu_ * r.max_speed / sigma_;
  return r;
}

template <int D>
void LaplaceProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  if (t_.empty() || drops_.size() < 2) return;
  const Result r = result();
  engine::io::CsvTable table(
      {"radius_m", "inverse_radius_per_m", "pressure_jump_Pa", "local_pressure_jump_Pa", "laplace_Pa"});
  for (std::size_t d = 0; d < drops_.size(); ++d)
    table.add_row({drops_[d].radius, r.inverse_radius[d], r.pressure_jump[d], r.local_pressure_jump[d],
                   (D - 1) * sigma_ * r.inverse_radius[d]});
  table.write(out / "laplace.csv");
  std::vector<std::string> columns{"t_ms"};  // the virial jumps over time: has it settled?
  for (const auto& drop : drops_) columns.push_back(fmt::format("jump_R{:.3g}mm_Pa", drop.radius * 1e3));
  engine::io::CsvTable series(columns);
  for (std::size_t s = 0; s < t_.size(); ++s) {
    std::vector<double> row{t_[s] * 1e3};
    row.insert(row.end(), jumps_[s].begin(), jumps_[s].end());
    series.add_row(row);
  }
  series.write(out / "laplace_series.csv");
  engine::io::CsvTable profile({"radius_m", "r_m", "r_over_R", "virial_pressure_Pa", "local_pressure_Pa"});
  for (std::size_t d = 0; d < profile_.size(); ++d)
    for (std::size_t b = 0; 3 * b < profile_[d].size(); ++b) {
      const double* shell = &profile_[d][3 * b];
      if (shell[2] == 0.0) continue;
      const double r = (b + 0.5) * profile_bin();
      profile.add_row({drops_[d].radius, r, r / drops_[d].radius, shell[0] / shell[2], shell[1] / shell[2]});
    }
  profile.write(out / "laplace_profile.csv");
  summary["sigma_effective"] = r.sigma_effective;
  summary["max_spurious_speed"] = r.max_speed;
  summary["laplace"] = {
      {"sigma_asked_N_per_m", sigma_},
      {"sigma_effective_N_per_m", r.sigma_effective},
      {"sigma_error", r.sigma_effective / sigma_ - 1.0},
      {"fit_intercept_Pa", r.fit.intercept},
      {"fit_r_squared", r.fit.r_squared},
      {"local_sigma_effective_N_per_m", r.sigma_effective_local},
      {"local_sigma_error", r.sigma_effective_local / sigma_ - 1.0},
      {"local_fit_intercept_Pa", r.local_fit.intercept},
      {"local_fit_r_squared", r.local_fit.r_squared},
      {"max_spurious_speed_m_per_s", r.max_speed},
      {"capillary_number", r.capillary_number},
      {"settle_time_s", settle_time_},
  };
}

template class LaplaceProbe<2>;
template class LaplaceProbe<3>;

}  // namespace sph::scenarios
