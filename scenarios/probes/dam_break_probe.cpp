#include "dam_break_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/io/csv.hpp"

namespace sph::scenarios {

const std::vector<ExperimentPoint>& martin_moyce_front() {
  static const std::vector<ExperimentPoint> points{
      {0.41, 1.11}, {0.84, 1.22}, {1.19, 1.44}, {1.43, 1.67}, {1.63, 1.89}, {1.83, 2.11}, {1.98, 2.33}, {2.20, 2.56},
      {2.32, 2.78}, {2.51, 3.00}, {2.65, 3.22}, {2.83, 3.44}, {2.98, 3.67}, {3.11, 3.89}, {3.33, 4.11}};
  return points;
}

template <int D>
double DamBreakProbe<D>::dimensionless_time(double t) const { return t * std::sqrt(2.0 * g_ / a_); }

template <int D>
void DamBreakProbe<D>::sample(const engine::Simulation<D>& sim) {
  const auto& p = sim.particles();
  double front = 0.0, height = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != engine::Kind::Fluid) continue;
    front = std::max(front, p.position[i][0]);
    if (p.position[i][0] < band_) height = std::max(height, p.position[i][D - 1]);
  }
  rows_.push_back({sim.time(), front + 0.5 * dx_, height + 0.5 * dx_});
}

template <int D>
double DamBreakProbe<D>::front_at(double T) const {
  for (std::size_t k = 1; k < rows_.size(); ++k) {
    const double T0 = dimensionless_time(rows_[k - 1].t), T1 = dimensionless_time(rows_[k].t);
    if (T0 <= T && T <= T1) {
      const double w = T1 > T0 ? (T - T0) / (T1 - T0) : 0.0;
      return ((1 - w) * rows_[k - 1].front + w * rows_[k].front) / a_;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

template <int D>
void DamBreakProbe<D>::report(const std::filesystem::path& out, nlohmann::json& summary) const {
  engine::io::CsvTable table({"t_s", "T", "Z", "column_height_m", "H_over_2a"});
  for (const auto& r : rows_)
    table.add_row({r.t, dimensionless_time(r.t), r.front / a_, r.height, r.height / (2.0 * a_)});
  table.write(out / "dam_break.csv");
  engine::io::CsvTable comparison({"T", "Z_experiment", "Z_sphdrop", "relative_error"});
  double worst = 0.0, sum = 0.0;
  int counted = 0;
  for (const auto& e : martin_moyce_front()) {
    const double z = front_at(e.T);
    if (!std::isfinite(z)) continue;
    comparison.add_row({e.T, e.Z, z, z / e.Z - 1.0});
    if (e.T <= 3.0) worst = std::max(worst, std::abs(z / e.Z - 1.0)), sum += std::abs(z / e.Z - 1.0), ++counted;
  }
  comparison.write(out / "dam_break_vs_experiment.csv");
  // The experiment's clock delay ΔT that minimises the mean error of Z(T − ΔT) up to T = 3.
  double best_shift = 0.0, best_mean = std::numeric_limits<double>::infinity(), best_worst = 0.0;
  for (double shift = 0.0; shift <= 0.6 + 1e-12; shift += 0.01) {
    double s = 0.0, w = 0.0;
    int n = 0;
    for (const auto& e : martin_moyce_front()) {
      if (e.T > 3.0) continue;
      const double z = e.T - shift <= 0.0 ? 1.0 : front_at(e.T - shift);  // before the surge: Z = 1
      if (!std::isfinite(z)) continue;
      s += std::abs(z / e.Z - 1.0), w = std::max(w, std::abs(z / e.Z - 1.0)), ++n;
    }
    if (n == counted && n > 0 && s / n < best_mean) best_shift = shift, best_mean = s / n, best_worst = w;
  }
  auto number_or_null = [&](double v) { return counted ? nlohmann::json(v) : nlohmann::json(nullptr); };
  summary["dam_break"] = {
      {"experiment", "Martin & Moyce (1952), n^2 = 2"},
      {"points_compared_up_to_T3", counted},
      {"max_relative_front_error_up_to_T3", number_or_null(worst)},
      {"mean_relative_front_error_up_to_T3", number_or_null(sum / std::max(counted, 1))},
      {"best_clock_delay_T", number_or_null(best_shift)},
      {"best_clock_delay_s", number_or_null(best_shift / std::sqrt(2.0 * g_ / a_))},
      {"max_relative_front_error_with_delay", number_or_null(best_worst)},
      {"mean_relative_front_error_with_delay", number_or_null(best_mean)},
  };
}

template class DamBreakProbe<2>;
template class DamBreakProbe<3>;

}  // namespace sph::scenarios
