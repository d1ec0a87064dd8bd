#pragma once
// Probe: the mode-2 deformation of a free drop over time, D = (I_xx − I_yy)/(I_xx + I_yy) in 2D
// and D = (I_zz − (I_xx + I_yy)/2)/tr I in 3D (I the gyration tensor), fitted by a damped cosine
// (MODEL.md pitfalls: zero crossings are fooled by particle noise). The undamped frequency
// ω0 = √(ω² + β²) gives the effective σ through Rayleigh's formula. Writes deformation.csv.
#include <vector>

#include "fit.hpp"
#include "scenarios/scene.hpp"

namespace sph::scenarios {

template <int D>
class OscillationProbe final : public Analyzer<D> {
 public:
  // sigma: the surface tension the run asked for (for Rayleigh's period); radius in m.
  OscillationProbe(double sigma, double rho0, double radius) : sigma_(sigma), rho0_(rho0), radius_(radius) {}
  void sample(const engine::Simulation<D>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override { out.put(t_), out.put(deformation_); }
  void load(engine::io::BinaryReader& in) override { in.get(t_), in.get(deformation_); }

  struct Result {
    DampedCosine fit;
    double period, rayleigh_period, sigma_effective;  // s, s, N/m
  };
  Result result() const;

 private:
  double sigma_, rho0_, radius_;
  std::vector<double> t_, deformation_;
};

extern template class OscillationProbe<2>;
extern template class OscillationProbe<3>;

}  // namespace sph::scenarios
