#include "lattice_probe.hpp"

#include <algorithm>
#include <cmath>

#include "engine/io/csv.hpp"
#include "engine/pair_loop.hpp"

namespace sph::scenarios {

namespace {
constexpr std::size_t rdf_bins = 40;  // of dx/20, up to 2 dx
}

template <int D>
bool LatticeProbe<D>::interior(const engine::Vec<D>& x) const {
  return ((x - centre_).cwiseAbs().array() < half_width_).all();
}

template <int D>
void LatticeProbe<D>::sample(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  double closest = 1e30, kinetic = 0.0;
  std::size_t counted = 0, clumped = 0;
  std::vector<double> rdf(rdf_bins, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == engine::Kind::Fluid) kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  auto measured = [&](std::size_t i) { return p.kind[i] == engine::Kind::Fluid && interior(p.position[i]); };
  // Each interior fluid particle's nearest fluid partner and its partners binned by r/dx, up to 2 dx.
  engine::gather_pairs<D>(
      engine::IndexRange{0, p.size()}, sim.neighbours(), engine::Segment::FluidNear, sim.model().narrow_support(),
      std::span<const engine::Vec<D>>(p.position), measured,
      [&](const engine::Pairs<D>& pairs) {
        const engine::Batch r_over_dx = pairs.r * (1.0 / dx_);
        engine::Histogram<rdf_bins> binned;
        binned.bin = engine::stdx::floor(r_over_dx * (rdf_bins / 2.0));
        return std::tuple{engine::Smallest{r_over_dx}, binned};
      },
      [&](std::size_t i, const std::tuple<double, std::array<double, rdf_bins>>& found) {
        if (!measured(i)) return;
        const auto& [nearest, bins] = found;
        ++counted;
        closest = std::min(closest, nearest);
        clumped += nearest < 0.5;
        for (std::size_t b = 0; b < rdf_bins; ++b) rdf[b] += bins[b];
      });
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
  for (std::size_t b = 0; b < rdf_bins; ++b) rdf.add_row({(static_cast<double>(b) + 0.5) * 2.0 / rdf_bins, rdf_[b]});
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
