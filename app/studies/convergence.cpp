#include "convergence.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "impact_cases.hpp"

namespace sph::app::studies {

namespace {
constexpr double experiment_phi_max = 1.30;
constexpr double stated_accuracy = 0.02;  // |φ_max − finest| / finest

// The root-mean-square difference of two φ(t) over the time both cover, on the first's samples.
double l2_distance(const ImpactOutcome& a, const ImpactOutcome& b) {
  const double end = std::min(a.t_ms.back(), b.t_ms.back());
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < a.t_ms.size() && a.t_ms[k] <= end; ++k) {
    const auto it = std::lower_bound(b.t_ms.begin(), b.t_ms.end(), a.t_ms[k]);
    if (it == b.t_ms.begin() || it == b.t_ms.end()) continue;
    const std::size_t j = static_cast<std::size_t>(it - b.t_ms.begin());
    const double w = (a.t_ms[k] - b.t_ms[j - 1]) / (b.t_ms[j] - b.t_ms[j - 1]);
    const double diff = a.phi[k] - ((1 - w) * b.phi[j - 1] + w * b.phi[j]);
    sum += diff * diff, ++n;
  }
  return n ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

struct Row {
  int dim;
  std::string kernel;
  double dx;
  ImpactOutcome run;
  double particles, steps;
  double error_vs_finest = 0, l2_vs_finest = 0;
};

const std::vector<std::string> kernel_names{"quintic-mod", "cubic", "wendland-c2"};

std::vector<int> dims_of(const StudyOptions& options) { return options.arguments.at("dims").get<std::vector<int>>(); }

// The kernels compared: all three, or the one the user's --set kernel=… names ("kernels").
std::vector<std::string> kernels_of(const StudyOptions& options) {
  return options.arguments.contains("kernels") ? options.arguments.at("kernels").get<std::vector<std::string>>()
                                               : kernel_names;
}

// One unit a run; a failed run enters the table with what it reached, as it always has.
class Convergence final : public Study {
 public:
  std::string name() const override { return "convergence"; }
  bool failed(const nlohmann::json&) const override { return false; }

  std::vector<Unit> units(const StudyOptions& options) const override {
    std::vector<Unit> units;
    for (int dim : dims_of(options)) {
      const std::vector<double> spacings =
          dim == 2 ? std::vector<double>{0.16e-3, 0.08e-3, 0.04e-3, 0.02e-3}
                   : std::vector<double>{0.16e-3, 0.12e-3, 0.1e-3, 0.08e-3, 0.0667e-3, 0.05e-3};
      for (const auto& kernel : kernels_of(options))
        for (double dx : spacings) {
          const Overrides overrides{{"kernel", kernel}, {"dx", format_number(dx)}, {"nu_wall", "0.01"},
                                    {"run_until", "phi_max"}, {"frame_every", "0"}};
          units.push_back(run_unit_spec(fmt::format("{}d_{}_dx{:g}mm", dim, kernel, dx * 1e3), "impact", dim, overrides,
                                        {{"kernel", kernel}, {"dx", dx}}));
        }
    }
    return units;
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override;
};

int Convergence::collect(const StudyOptions& options, const std::vector<UnitResult>& results) const {
  const std::vector<int> dims = dims_of(options);
  std::vector<Row> rows;
  for (const auto& [unit, folder, summary] : results)
    rows.push_back({unit.spec["dim"].get<int>(), unit.spec["kernel"].get<std::string>(), unit.spec["dx"].get<double>(),
                    read_impact(folder, unit.name), summary["particles"].get<double>(), summary["steps"].get<double>()});
  // Errors against each (dimension, kernel)'s finest run.
  engine::io::CsvTable table({"dim", "kernel", "dx_mm", "particles", "steps", "wall_time_s", "phi_max",
                              "error_vs_experiment", "error_vs_finest", "l2_phi_vs_finest"});
  nlohmann::json summary = {{"stated_accuracy", stated_accuracy}};
  for (int dim : dims)
    for (const auto& kernel : kernels_of(options)) {
      std::vector<Row*> group;
      for (auto& r : rows)
        if (r.dim == dim && r.kernel == kernel) group.push_back(&r);
      const Row* finest = group.back();
      std::vector<double> log_dx, log_error;
      for (Row* r : group) {
        r->error_vs_finest = r->run.phi_max / finest->run.phi_max - 1.0;
        r->l2_vs_finest = r == finest ? 0.0 : l2_distance(r->run, finest->run);
        if (r != finest && std::abs(r->error_vs_finest) > 0)
          log_dx.push_back(std::log(r->dx)), log_error.push_back(std::log(std::abs(r->error_vs_finest)));
      }
      // Observed order: the slope of log |error vs finest| against log dx.
      double order = std::numeric_limits<double>::quiet_NaN();
      if (log_dx.size() >= 2) {
        const double n = static_cast<double>(log_dx.size());
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (std::size_t k = 0; k < log_dx.size(); ++k)
          sx += log_dx[k], sy += log_error[k], sxx += log_dx[k] * log_dx[k], sxy += log_dx[k] * log_error[k];
        order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      }
      summary["order"][fmt::format("{}d_{}", dim, kernel)] = std::isfinite(order) ? nlohmann::json(order) : nlohmann::json(nullptr);
    }
  for (const auto& r : rows)
    table.add_text_row({std::to_string(r.dim), r.kernel, format_number(r.dx * 1e3), format_number(r.particles),
                        format_number(r.steps), format_number(r.run.wall_time_s), format_number(r.run.phi_max),
                        format_number(r.run.phi_max / experiment_phi_max - 1.0), format_number(r.error_vs_finest),
                        format_number(r.l2_vs_finest)});
  table.write(options.out / "convergence.csv");
  // The quickest run within the stated accuracy of its kernel's finest, every finer run of the
  // kernel within it too (a lucky coarse point of a non-monotone sequence does not count; the
  // finest themselves are excluded: they define the reference), per dimension.
  auto settled = [&](const Row& r) {
    for (const auto& finer : rows)
      if (finer.dim == r.dim && finer.kernel == r.kernel && finer.dx <= r.dx &&
          std::abs(finer.error_vs_finest) > stated_accuracy)
        return false;
    return true;
  };
  for (int dim : dims) {
    const Row* best = nullptr;
    for (const auto& r : rows)
      if (r.dim == dim && r.l2_vs_finest > 0 && settled(r) && (!best || r.run.wall_time_s < best->run.wall_time_s))
        best = &r;
    const std::string verdict =
        best ? fmt::format("{}D: {} at dx = {:g} mm is the quickest within {:.0f}% of its finest run's phi_max "
                           "and so is every finer run ({:.1f} s, error {:+.2f}%)", dim, best->kernel, best->dx * 1e3, 100 * stated_accuracy,
                           best->run.wall_time_s, 100 * best->error_vs_finest)
             : fmt::format("{}D: no coarser run is within {:.0f}% of its finest", dim, 100 * stated_accuracy);
    summary["quickest"].push_back(verdict);
    fmt::print("{}\n", verdict);
  }
  engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  fmt::print("{}", table.text());
  make_plot("plot_convergence.py", {options.out.string()});
  return 0;
}
}  // namespace

const Study& convergence_study() {
  static const Convergence study;
  return study;
}

}  // namespace sph::app::studies
