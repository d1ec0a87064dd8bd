#pragma once
// Probe: the outline of a 2D body. The fluid's outermost particle in each of 72 angular sectors
// about the centre of mass gives the boundary radius r(θ) (plus dx/2, the half spacing a particle
// stands for); circularity = min r / max r (1 for a circle, 1/√2 for a square), and the mean
// radius is compared with that of the circle of equal area, √(A/π), A = M/ρ0. Writes shape.csv.
#include <vector>

#include "scenarios/scene.hpp"

namespace sph::scenarios {

class ShapeProbe final : public Analyzer<2> {
 public:
  ShapeProbe(double dx, double rho0) : dx_(dx), rho0_(rho0) {}
  void sample(const engine::Simulation<2>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override { out.put(rows_); }
  void load(engine::io::BinaryReader& in) override { in.get(rows_); }

  struct Row {
    double t, mean_radius, circularity, equal_area_radius;
  };
  const std::vector<Row>& rows() const { return rows_; }

 private:
  double dx_, rho0_;
  std::vector<Row> rows_;
};

}  // namespace sph::scenarios
