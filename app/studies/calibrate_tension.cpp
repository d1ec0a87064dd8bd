#include "calibrate_tension.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <ctime>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "scenarios/calibrations.hpp"
#include "scenarios/numerics.hpp"
#include "scenarios/tension.hpp"

namespace sph::app::studies {

namespace {
constexpr double paper_k = 0.00966;  // the paper's figure for σ = 0.072 N/m (units and h/dx unstated)

const std::vector<std::string> run_columns{"run", "k", "k_over_continuum", "sigma_effective", "period_ms",
                                           "rayleigh_period_ms", "period_error", "wall_time_s"};

// The calibration's configuration: the oscillation scene's parameters with the user's --set.
struct Configuration {
  scenarios::ParamSet params;
  scenarios::Resolution res;
  double sigma, k_continuum;
};

Configuration configuration(const StudyOptions& options) {
  const scenarios::Scene* scene = scenarios::find_scene("oscillation");
  scenarios::ParamSet params = scene->parameters(options.dim);
  for (const auto& [k, v] : options.common) params.set(k, v);
  const scenarios::Resolution res = scenarios::resolution(params);
  const double sigma = options.arguments.at("sigma").get<double>();
  const double k_continuum = scenarios::continuum_k(options.dim, sigma, params.real("rho0"), res.tension_h);
  return {params, res, sigma, k_continuum};
}

// One unit: the calibration is a sequence of runs, each chosen from the last.
class TensionCalibration final : public Study {
 public:
  std::string name() const override { return "calibrate-tension"; }
  std::string scene() const override { return "oscillation"; }

  std::vector<Unit> units(const StudyOptions& options) const override {
    const double sigma = options.arguments.at("sigma").get<double>();
    if (!(sigma > 0.0 && sigma <= 10.0)) throw scenarios::BadInput("--sigma must be in (0, 10] N/m");
    return {{"calibration", nlohmann::json::object()}};
  }

  void run(const StudyOptions& options, const Unit& unit) const override {
    StudyOptions o = options;
    o.out = options.out / unit.name;
    const Configuration c = configuration(options);
    nlohmann::json runs = nlohmann::json::array();
    double k = c.k_continuum, period = 0, rayleigh = 0, error = 1.0;
    int run = 0;
    for (; run < 4 && std::abs(error) > 0.005; ++run) {
      const CaseResult result = run_case(o, "oscillation", fmt::format("run{}", run),
                                         {{"sigma", format_number(c.sigma)}, {"k", fmt::format("{:.10g}", k)}});
      if (result.exit_code != 0) throw std::runtime_error("oscillation run failed: " + result.summary.value("failure", ""));
      const auto& osc = result.summary["oscillation"];
      const double sigma_effective = osc["sigma_effective_N_per_m"].get<double>();
      period = osc["period_ms"].get<double>();
      rayleigh = osc["rayleigh_period_ms"].get<double>();
      error = osc["undamped_period_ms"].get<double>() / rayleigh - 1.0;
      runs.push_back({static_cast<double>(run), k, k / c.k_continuum, sigma_effective, period, rayleigh, error,
                      result.summary["wall_time_s"].get<double>()});
      if (std::abs(error) > 0.005) k *= c.sigma / sigma_effective;
    }
    const nlohmann::json summary = {{"k_calibrated", k}, {"period_ms", period}, {"rayleigh_period_ms", rayleigh},
                                    {"final_period_error", error}, {"runs", runs}};
    engine::io::write_atomically(o.out / "summary.json", summary.dump(2) + "\n");
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override {
    const nlohmann::json& s = results.front().summary;
    const Configuration c = configuration(options);
    const auto& res = c.res;
    engine::io::CsvTable runs(run_columns);
    for (const auto& row : s["runs"]) runs.add_row(row.get<std::vector<double>>());
    runs.write(options.out / "calibration.csv");
    const double k = s["k_calibrated"].get<double>(), error = s["final_period_error"].get<double>();
    const double period = s["period_ms"].get<double>(), rayleigh = s["rayleigh_period_ms"].get<double>();
    const double ratio = k / c.k_continuum;
    nlohmann::json summary = {
        {"dim", options.dim}, {"kernel", kernels::to_string(res.kernel)}, {"h_over_dx", res.h_over_dx},
        {"tension_h_factor", res.tension_h_factor}, {"dx", res.dx}, {"sigma", c.sigma},
        {"k_continuum", c.k_continuum}, {"k_calibrated", k}, {"k_ratio", ratio}, {"k_paper", paper_k},
        {"final_period_error", error}, {"runs", s["runs"].size()}, {"converged", std::abs(error) <= 0.005},
    };
    engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
    fmt::print("{}", runs.text());
    fmt::print("sigma {} N/m, {}D, kernel {}, h/dx {}, h~/h {}, dx {} m:\n"
               "  continuum k  {:.5g} m^5/(kg s^2)   (sigma = C_D k rho0^2 h~, MODEL.md fact 3)\n"
               "  calibrated k {:.5g} m^5/(kg s^2)   ({:.3f} x continuum; period within {:.2f}% of Rayleigh's)\n"
               "  paper's k    {:.5g}                (units and h/dx unstated; not an input)\n",
               c.sigma, options.dim, kernels::to_string(res.kernel), res.h_over_dx, res.tension_h_factor, res.dx,
               c.k_continuum, k, ratio, 100 * std::abs(error), paper_k);
    if (options.arguments.at("write").get<bool>()) {
      const std::vector<std::string> row{std::to_string(options.dim), std::string(kernels::to_string(res.kernel)),
                                         format_number(res.h_over_dx), format_number(res.tension_h_factor),
                                         fmt::format("{:.6f}", ratio), format_number(c.sigma), format_number(res.dx),
                                         format_number(0.5 * c.params.real("d0")), fmt::format("{:.4f}", period),
                                         fmt::format("{:.4f}", rayleigh), today()};
      const auto table = scenarios::write_calibration_row("tension_calibration.csv", row, 4);
      fmt::print("wrote {} (the next run with these calibrations uses it)\n", table.string());
    }
    return std::abs(error) <= 0.005 ? 0 : 3;
  }
};
}  // namespace

const Study& tension_calibration() {
  static const TensionCalibration study;
  return study;
}

}  // namespace sph::app::studies
