#include "oscillation_probe.hpp"

#include <cmath>
#include <numbers>

#include "engine/diagnostics.hpp"
#include "engine/io/csv.hpp"
#include "scenarios/rayleigh.hpp"

namespace sph::scenarios {

template <int D>
void OscillationProbe<D>::sample(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  const engine::Vec<D> centre = engine::fluid_centre_of_mass(p);
  engine::Vec<D> second = engine::Vec<D>::Zero();  // diagonal of the gyration tensor
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == engine::Kind::Fluid) second += p.mass[i] * (p.position[i] - centre).cwiseAbs2();
  const double trace = second.sum();
  const double deformation = D == 2 ? (second[0] - second[1]) / trace
                                    : (second[D - 1] - 0.5 * (second[0] + second[1])) / trace;
  t_.push_back(sim.time());
  deformation_.push_back(deformation);
}

template <int D>
typename OscillationProbe<D>::Result OscillationProbe<D>::result() const {
  Result r;
  r.rayleigh_period = rayleigh_period(D, 2, sigma_, rho0_, radius_);
  const double omega_r = 2.0 * std::numbers::pi / r.rayleigh_period;
  r.fit = fit_damped_cosine(t_, deformation_, 0.2 * omega_r, 5.0 * omega_r);
  r.period = 2.0 * std::numbers::pi / r.fit.omega;
  const double omega0 = std::hypot(r.fit.omega, r.fit.damping);
  r.sigma_effective = sigma_from_omega(D, 2, omega0, rho0_, radius_);
  return r;
}

template <int D>
void OscillationProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  if (t_.size() < 8) return;
  const Result r = result();
  engine::io::CsvTable table({"t_ms", "deformation", "fit"});
  for (std::size_t k = 0; k < t_.size(); ++k) table.add_row({1e3 * t_[k], deformation_[k], r.fit.value(t_[k])});
  table.write(out / "deformation.csv");
  summary["period_ms"] = 1e3 * r.period;
  summary["rayleigh_period_ms"] = 1e3 * r.rayleigh_period;
  summary["oscillation"] = {
      {"period_ms", 1e3 * r.period},
      {"undamped_period_ms", 2e3 * std::numbers::pi / std::hypot(r.fit.omega, r.fit.damping)},
      {"rayleigh_period_ms", 1e3 * r.rayleigh_period},
      {"period_error", r.period / r.rayleigh_period - 1.0},
      {"damping_rate_per_s", r.fit.damping},
      {"amplitude", r.fit.amplitude},
      {"fit_r_squared", r.fit.r_squared},
      {"sigma_asked_N_per_m", sigma_},
      {"sigma_effective_N_per_m", r.sigma_effective},
  };
}

template class OscillationProbe<2>;
template class OscillationProbe<3>;

}  // namespace sph::scenarios
