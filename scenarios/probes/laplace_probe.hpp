#pragma once
// Probe: the Laplace pressure jump of drops at rest. For each drop the mechanical pressure inside,
// its virial (kinetic part plus the pressure and cohesion pairs, engine/virial_pressure.hpp),
// averaged over its interior (r < R − 2h̃, at least R/3: the surface layer, where the cohesion
// kernel is cut, is excluded) and over time after settling, against the outside pressure 0.
// The local sum p + p̃ = p − k ρ̃² is reported beside it: it is the virial's continuum limit at
// rest, and the two differ by the discrete kernel sums' error times the bulk pressure k ρ0².
// Particle-scale stress noise (±100 Pa in 2D at dx = 0.04 mm) is of the order of the jump itself,
// so the averages over many particles and samples are what make it measurable. A straight-line
// fit of P against 1/R over the drops gives the effective σ: P = σ/R (2D), 2σ/R (3D). Also the
// spurious currents: the largest speed and the capillary number μ|u|max/σ after it settles.
// Written: laplace.csv (the jumps), laplace_series.csv (over time), laplace_profile.csv (P(r)).
#include <vector>

#include "fit.hpp"
#include "scenarios/scene.hpp"

namespace sph::scenarios {

template <int D>
class LaplaceProbe final : public Analyzer<D> {
 public:
  struct DropRange {
    std::uint32_t first_id, end_id;  // particle ids [first, end)
    engine::Vec<D> centre;
    double radius;
  };
  LaplaceProbe(std::vector<DropRange> drops, double sigma, double k, double mu, double tension_h, double settle_time)
      : drops_(std::move(drops)), sigma_(sigma), k_(k), mu_(mu), tension_h_(tension_h), settle_time_(settle_time) {}
  void sample(const engine::Simulation<D>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override {
    out.put(jumps_), out.put(local_jumps_), out.put(profile_), out.put(max_speed_), out.put(t_);
  }
  void load(engine::io::BinaryReader& in) override {
    in.get(jumps_), in.get(local_jumps_), in.get(profile_), in.get(max_speed_), in.get(t_);
  }

  struct Result {
    std::vector<double> inverse_radius, pressure_jump;  // 1/m, Pa (virial, time-averaged after settling)
    std::vector<double> local_pressure_jump;            // Pa (p − k ρ̃², likewise)
    Line fit, local_fit;
    double sigma_effective, sigma_effective_local, max_speed, capillary_number;
  };
  Result result() const;

 private:
  std::vector<DropRange> drops_;
  double sigma_, k_, mu_, tension_h_, settle_time_;
  std::vector<std::vector<double>> jumps_, local_jumps_;  // per sample, per drop
  std::vector<double> virial_;                            // per particle, scratch
  // The radial profile after settling: per drop, per shell of width h̃/2 out to R + 2h̃, the sums
  // of the virial and the local pressure and the particle count, interleaved.
  std::vector<std::vector<double>> profile_;
  double profile_bin() const { return 0.5 * tension_h_; }
  std::size_t profile_bins(const DropRange& drop) const {
    return static_cast<std::size_t>((drop.radius + 2.0 * tension_h_) / profile_bin()) + 1;
  }
  std::vector<double> max_speed_;
  std::vector<double> t_;
};

extern template class LaplaceProbe<2>;
extern template class LaplaceProbe<3>;

}  // namespace sph::scenarios
