#pragma once
// Probe: the drop as a body. Centre of mass and its velocity, the largest particle speed, kinetic
// energy, the aspect ratio of its gyration tensor (1 for a round drop), its lowest point and, with
// a wall, how many fluid particles are below the wall's top layer (never any, if the wall holds).
// Written to drop.csv.
#include <optional>
#include <vector>

#include "scenarios/scene.hpp"

namespace sph::scenarios {

template <int D>
class DropProbe final : public Analyzer<D> {
 public:
  explicit DropProbe(std::optional<double> wall_top = std::nullopt) : wall_top_(wall_top) {}
  void sample(const engine::Simulation<D>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override { out.put(rows_); }
  void load(engine::io::BinaryReader& in) override { in.get(rows_); }

  struct Row {
    double t;
    engine::Vec<D> centre, centre_velocity;
    double max_speed, kinetic, aspect_ratio, lowest;
    std::size_t below_wall;
  };
  const std::vector<Row>& rows() const { return rows_; }

 private:
  std::optional<double> wall_top_;
  std::vector<Row> rows_;
};

extern template class DropProbe<2>;
extern template class DropProbe<3>;

}  // namespace sph::scenarios
