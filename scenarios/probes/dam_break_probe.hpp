#pragma once
// Probe: the dam break's surge front x(t) (the furthest fluid particle along the tank floor, plus
// dx/2) and the column height at the left wall (the highest fluid particle within `band` of it:
// a dynamic-boundary wall holds the fluid about h away), in Martin & Moyce's dimensionless form
// Z = x/a, T = t √(2g/a), compared with their experiment (n² = 2) at every point up to T = 3.
// Also reports the delay ΔT of the experiment's clock that fits the front best: the experiment
// started its clock as the gate began to lift, so its surge starts late.
// Writes dam_break.csv and dam_break_vs_experiment.csv.
#include <vector>

#include "scenarios/scene.hpp"

namespace sph::scenarios {

template <int D>
class DamBreakProbe final : public Analyzer<D> {
 public:
  DamBreakProbe(double width, double gravity, double dx, double band)
      : a_(width), g_(gravity), dx_(dx), band_(band) {}
  void sample(const engine::Simulation<D>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override { out.put(rows_); }
  void load(engine::io::BinaryReader& in) override { in.get(rows_); }

  struct Row {
    double t, front, height;  // s, m, m
  };
  const std::vector<Row>& rows() const { return rows_; }
  double dimensionless_time(double t) const;
  // Z(T) interpolated from the samples (NaN outside them).
  double front_at(double T) const;

 private:
  double a_, g_, dx_, band_;
  std::vector<Row> rows_;
};

// Martin & Moyce (1952), Phil. Trans. R. Soc. Lond. A 244:312–324, the collapse of a column of
// height 2a (n² = 2): surge front Z = x/a against T = t √(2g/a), as tabulated from their paper
// in open-source validation suites (e.g. Lethe's dam-break example).
struct ExperimentPoint {
  double T, Z;
};
const std::vector<ExperimentPoint>& martin_moyce_front();

extern template class DamBreakProbe<2>;
extern template class DamBreakProbe<3>;

}  // namespace sph::scenarios
