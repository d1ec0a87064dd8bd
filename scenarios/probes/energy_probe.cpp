#include "energy_probe.hpp"

#include <algorithm>
#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/io/csv.hpp"

namespace sph::scenarios {

template <int D>
void EnergyProbe<D>::sample(const engine::Simulation<D>& sim) {
  const engine::Energy e = engine::energy(sim);
  rows_.push_back({sim.time(), e.kinetic, e.internal, e.cohesion, e.gravity});
}

template <int D>
void EnergyProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  engine::io::CsvTable table({"t_ms", "kinetic_J", "internal_J", "cohesion_J", "gravity_J", "total_J"});
  double max_kinetic = 0.0;
  for (const auto& r : rows_) {
    table.add_row({1e3 * r.t, r.kinetic, r.internal, r.cohesion, r.gravity, r.total()});
    max_kinetic = std::max(max_kinetic, r.kinetic);
  }
  table.write(out / "energy.csv");
  if (rows_.empty()) return;
  const double drift = rows_.back().total() - rows_.front().total();
  summary["energy"] = {
      {"initial_total_J", rows_.front().total()},
      {"final_total_J", rows_.back().total()},
      {"drift_J", drift},
      {"max_kinetic_J", max_kinetic},
      {"drift_over_max_kinetic", max_kinetic > 0 ? drift / max_kinetic : 0.0},
  };
}

template class EnergyProbe<2>;
template class EnergyProbe<3>;

}  // namespace sph::scenarios
