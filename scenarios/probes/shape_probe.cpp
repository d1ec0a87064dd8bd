#include "shape_probe.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/diagnostics.hpp"
#include "engine/io/csv.hpp"

namespace sph::scenarios {

void ShapeProbe::sample(const engine::Simulation<2>& sim) {
  const auto& p = sim.particles();
  const engine::Vec<2> centre = engine::fluid_centre_of_mass(p);
  constexpr int sectors = 72;
  std::vector<double> outer(sectors, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    const engine::Vec<2> r = p.position[i] - centre;
    const double angle = std::atan2(r[1], r[0]) + std::numbers::pi;
    const int s = std::min(sectors - 1, static_cast<int>(angle / (2 * std::numbers::pi) * sectors));
    outer[s] = std::max(outer[s], r.norm() + 0.5 * dx_);
  }
  const auto [lo, hi] = std::minmax_element(outer.begin(), outer.end());
  double mean = 0.0;
  for (double r : outer) mean += r / sectors;
  const double area = engine::fluid_mass(p) / rho0_;
  rows_.push_back({sim.time(), mean, *hi > 0 ? *lo / *hi : 0.0, std::sqrt(area / std::numbers::pi)});
}

void ShapeProbe::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  engine::io::CsvTable table({"t_ms", "mean_radius_m", "circularity", "equal_area_radius_m"});
  for (const auto& r : rows_) table.add_row({1e3 * r.t, r.mean_radius, r.circularity, r.equal_area_radius});
  table.write(out / "shape.csv");
  if (rows_.empty()) return;
  const Row& first = rows_.front();
  const Row& last = rows_.back();
  summary["shape"] = {
      {"initial_circularity", first.circularity},
      {"final_circularity", last.circularity},
      {"final_radius_m", last.mean_radius},
      {"equal_area_radius_m", last.equal_area_radius},
      {"radius_error", last.mean_radius / last.equal_area_radius - 1.0},
  };
}

}  // namespace sph::scenarios
