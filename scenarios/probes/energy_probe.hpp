#pragma once
// Probe: the energy budget over time (kinetic, Tait internal, cohesion pair potential, gravity),
// written to energy.csv; the summary gets its drift.
#include <vector>

#include "scenarios/scene.hpp"

namespace sph::scenarios {

template <int D>
class EnergyProbe final : public Analyzer<D> {
 public:
  void sample(const engine::Simulation<D>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override { out.put(rows_); }
  void load(engine::io::BinaryReader& in) override { in.get(rows_); }

  struct Row {
    double t, kinetic, internal, cohesion, gravity;
    double total() const { return kinetic + internal + cohesion + gravity; }
  };
  const std::vector<Row>& rows() const { return rows_; }

 private:
  std::vector<Row> rows_;
};

extern template class EnergyProbe<2>;
extern template class EnergyProbe<3>;

}  // namespace sph::scenarios
