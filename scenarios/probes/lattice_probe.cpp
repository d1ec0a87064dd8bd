#include "lattice_probe.hpp"

#include <algorithm>
#include <cmath>

#include "engine/io/csv.hpp"

namespace sph::scenarios {

namespace {
constexpr int rdf_bins = 40;  // of dx/20, up to 2 dx
}

template <int D>
bool LatticeProbe<D>::interior(const engine::Vec<D>& x) const {
  return ((x - centre_).cwiseAbs().array() < half_width_).all();
}

template <int D>
void LatticeProbe<D>::sample(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  const auto& list = sim.neighbours();
  double closest = 1e30, kinetic = 0.0;
  std::size_t counted = 0, clumped = 0;
  std::vector<double> rdf(rdf_bins, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    if (!interior(p.position[i])) continue;
    ++counted;
    double nearest = 1e30;
    for (std::uint32_t j : list.of(i, engine::Segment::FluidNear)) {
      const double r = (p.position[i] - p.position[j]).norm() / dx_;
      nearest = std::min(nearest, r);
      const int bin = static_cast<int>(r * rdf_bins / 2.0);
      if (bin < rdf_bins) rdf[bin] += 1.0;
    }
    closest = std::min(closest, nearest);
    clumped += nearest < 0.5;
  }
  rows_.push_back({sim.time(), closest, counted ? static_cast<double>(clumped) / counted : 0.0, kinetic});
  rdf_ = std::move(rdf);
}

template <int D>
void LatticeProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  engine::io::CsvTable table({"t_ms", "min_pair_distance_over_dx", "clumped_fraction", "kinetic_J"});
  double overall = 1e30, worst_clumped = 0.0;
  for (const auto& r : rows_) {
    table.add_row({1e3 * r.t, r.min_pair_distance_over_dx, r.clumped_fraction, r.kinetic});
    overall = std::min(overall, r.min_pair_distance_over_dx);
    worst_clumped = std::max(worst_clumped, r.clumped_fraction);
  }
  table.write(out / "lattice.csv");
  engine::io::CsvTable rdf({"r_over_dx", "pairs"});
  for (int b = 0; b < rdf_bins; ++b) rdf.add_row({(b + 0.5) * 2.0 / rdf_bins, rdf_[static_cast<std::size_t>(b)]});
  rdf.write(out / "rdf.csv");
  if (rows_.empty()) return;
  summary["min_pair_distance_over_dx"] = overall;
  summary["lattice"] = {
      {"min_pair_distance_over_dx", overall},
      {"final_min_pair_distance_over_dx", rows_.back().min_pair_distance_over_dx},
      {"max_clumped_fraction", worst_clumped},
      {"initial_kinetic_J", rows_.front().kinetic},
      {"final_kinetic_J", rows_.back().kinetic},
  };
}

template class LatticeProbe<2>;
template class LatticeProbe<3>;

}  // namespace sph::scenarios
