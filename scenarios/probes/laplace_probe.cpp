#include "laplace_probe.hpp"

#include <algorithm>

#include "engine/io/csv.hpp"

namespace sph::scenarios {

template <int D>
void LaplaceProbe<D>::sample(engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  std::vector<double> sum(drops_.size(), 0.0), count(drops_.size(), 0.0);
  double max_speed = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    max_speed = std::max(max_speed, p.velocity[i].norm());
    for (std::size_t d = 0; d < drops_.size(); ++d) {
      const auto& drop = drops_[d];
      if (p.id[i] < drop.first_id || p.id[i] >= drop.end_id) continue;
      const double interior = std::max(drop.radius - 2.0 * tension_h_, drop.radius / 3.0);
      if ((p.position[i] - drop.centre).norm() < interior) {
        const double rho_t = p.tension_density[i];
        sum[d] += p.pressure[i] - k_ * rho_t * rho_t;  // P = p + p̃, p̃ = −k ρ̃² (eq. 5)
        count[d] += 1.0;
      }
    }
  }
  std::vector<double> jumps(drops_.size());
  for (std::size_t d = 0; d < drops_.size(); ++d) jumps[d] = count[d] > 0 ? sum[d] / count[d] : 0.0;
  jumps_.push_back(jumps);
  max_speed_.push_back(max_speed);
  t_.push_back(sim.time());
}

template <int D>
typename LaplaceProbe<D>::Result LaplaceProbe<D>::result() const {
  Result r;
  std::vector<double> mean(drops_.size(), 0.0);
  double samples = 0.0;
  r.max_speed = 0.0;
  for (std::size_t s = 0; s < t_.size(); ++s) {
    if (t_[s] < settle_time_) continue;
    for (std::size_t d = 0; d < drops_.size(); ++d) mean[d] += jumps_[s][d];
    r.max_speed = std::max(r.max_speed, max_speed_[s]);
    samples += 1.0;
  }
  for (std::size_t d = 0; d < drops_.size(); ++d) {
    r.inverse_radius.push_back(1.0 / drops_[d].radius);
    r.pressure_jump.push_back(samples > 0 ? mean[d] / samples : 0.0);
  }
  r.fit = fit_line(r.inverse_radius, r.pressure_jump);
  r.sigma_effective = r.fit.slope / (D - 1);
  r.capillary_number = mu_ * r.max_speed / sigma_;
  return r;
}

template <int D>
void LaplaceProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  if (t_.empty() || drops_.size() < 2) return;
  const Result r = result();
  engine::io::CsvTable table({"radius_m", "inverse_radius_per_m", "pressure_jump_Pa", "laplace_Pa"});
  for (std::size_t d = 0; d < drops_.size(); ++d)
    table.add_row({drops_[d].radius, r.inverse_radius[d], r.pressure_jump[d], (D - 1) * sigma_ * r.inverse_radius[d]});
  table.write(out / "laplace.csv");
  summary["sigma_effective"] = r.sigma_effective;
  summary["max_spurious_speed"] = r.max_speed;
  summary["laplace"] = {
      {"sigma_asked_N_per_m", sigma_},
      {"sigma_effective_N_per_m", r.sigma_effective},
      {"sigma_error", r.sigma_effective / sigma_ - 1.0},
      {"fit_intercept_Pa", r.fit.intercept},
      {"fit_r_squared", r.fit.r_squared},
      {"max_spurious_speed_m_per_s", r.max_speed},
      {"capillary_number", r.capillary_number},
      {"settle_time_s", settle_time_},
  };
}

template class LaplaceProbe<2>;
template class LaplaceProbe<3>;

}  // namespace sph::scenarios
