#pragma once
// Probe: particle pairing and clumping in the interior of a lattice block (fluid particles more
// than 3h from every wall, so the boundaries do not matter). The smallest pair distance over dx,
// the fraction of particles with a neighbour closer than dx/2 (clumped), the kinetic energy, and
// at the end the radial distribution of pair distances up to 2 dx. Writes lattice.csv and rdf.csv.
#include <vector>

#include "scenarios/scene.hpp"

namespace sph::scenarios {

template <int D>
class LatticeProbe final : public Analyzer<D> {
 public:
  // The interior: |x_d − centre_d| < half_width for every axis.
  LatticeProbe(engine::Vec<D> centre, double half_width, double dx)
      : centre_(centre), half_width_(half_width), dx_(dx) {}
  void sample(const engine::Simulation<D>& sim) override;
  void report(const std::filesystem::path& out, nlohmann::json& summary) const override;
  void save(engine::io::BinaryWriter& out) const override { out.put(rows_), out.put(rdf_); }
  void load(engine::io::BinaryReader& in) override { in.get(rows_), in.get(rdf_); }

  struct Row {
    double t, min_pair_distance_over_dx, clumped_fraction, kinetic;
  };
  const std::vector<Row>& rows() const { return rows_; }

 private:
  bool interior(const engine::Vec<D>& x) const;
  engine::Vec<D> centre_;
  double half_width_, dx_;
  std::vector<Row> rows_;
  std::vector<double> rdf_;  // pair counts per bin of dx/20 up to 2 dx, at the last sample
};

extern template class LatticeProbe<2>;
extern template class LatticeProbe<3>;

}  // namespace sph::scenarios
