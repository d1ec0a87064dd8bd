#include "drop_probe.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/io/csv.hpp"

namespace sph::scenarios {

template <int D>
void DropProbe<D>::sample(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  Row row;
  row.t = sim.time();
  row.centre = engine::fluid_centre_of_mass(p);
  const double mass = engine::fluid_mass(p);
  row.centre_velocity = engine::fluid_momentum(p) / mass;
  row.max_speed = row.kinetic = 0.0;
  row.lowest = std::numeric_limits<double>::infinity();
  row.below_wall = 0;
  Eigen::Matrix<double, D, D> gyration = Eigen::Matrix<double, D, D>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    const engine::Vec<D> r = p.position[i] - row.centre;
    gyration += p.mass[i] * r * r.transpose();
    row.max_speed = std::max(row.max_speed, p.velocity[i].norm());
    row.kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    row.lowest = std::min(row.lowest, p.position[i][D - 1]);
    if (wall_top_ && p.position[i][D - 1] < *wall_top_) ++row.below_wall;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eigen(gyration / mass);
  const auto& values = eigen.eigenvalues();
  row.aspect_ratio = std::sqrt(values.maxCoeff() / values.minCoeff());
  rows_.push_back(row);
}

template <int D>
void DropProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  std::vector<std::string> columns{"t_ms"};
  for (int d = 0; d < D; ++d) columns.push_back(std::string("centre_") + "xyz"[d] + "_m");
  for (int d = 0; d < D; ++d) columns.push_back(std::string("centre_v") + "xyz"[d] + "_m_per_s");
  for (const char* c : {"max_speed_m_per_s", "kinetic_J", "aspect_ratio", "lowest_m", "below_wall"})
    columns.push_back(c);
  engine::io::CsvTable table(columns);
  std::size_t crossed = 0;
  for (const auto& r : rows_) {
    std::vector<double> values{1e3 * r.t};
    for (int d = 0; d < D; ++d) values.push_back(r.centre[d]);
    for (int d = 0; d < D; ++d) values.push_back(r.centre_velocity[d]);
    for (double v : {r.max_speed, r.kinetic, r.aspect_ratio, r.lowest, static_cast<double>(r.below_wall)})
      values.push_back(v);
    table.add_row(values);
    crossed = std::max(crossed, r.below_wall);
  }
  table.write(out / "drop.csv");
  if (rows_.empty()) return;
  const Row& first = rows_.front();
  const Row& last = rows_.back();
  double max_kinetic = 0.0;
  for (const auto& r : rows_) max_kinetic = std::max(max_kinetic, r.kinetic);
  summary["drop"] = {
      {"centre_drift_m", (last.centre - first.centre).norm()},
      {"final_max_speed_m_per_s", last.max_speed},
      {"final_kinetic_J", last.kinetic},
      {"max_kinetic_J", max_kinetic},
      {"final_aspect_ratio", last.aspect_ratio},
      {"final_lowest_m", last.lowest},
      {"most_particles_below_wall", crossed},
  };
}

template class DropProbe<2>;
template class DropProbe<3>;

}  // namespace sph::scenarios
