#include "calibrate_tension.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <ctime>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "scenarios/numerics.hpp"
#include "scenarios/tension.hpp"

#ifndef SPHDROP_SOURCE_DIR
#define SPHDROP_SOURCE_DIR "."
#endif

namespace sph::studies {

namespace {
constexpr double paper_k = 0.00966;  // the paper's figure for σ = 0.072 N/m (units and h/dx unstated)

}  // namespace

int calibrate_tension(const StudyOptions& options, double sigma, bool write_table) {
  if (!(sigma > 0.0 && sigma <= 10.0)) throw scenarios::BadInput("--sigma must be in (0, 10] N/m");
  check_study(options, "oscillation");
  const scenarios::Scene* scene = scenarios::find_scene("oscillation");
  scenarios::ParamSet params = scene->parameters(options.dim);
  for (const auto& [k, v] : options.common) params.set(k, v);
  const scenarios::Resolution res = scenarios::resolution(params);
  const double rho0 = params.real("rho0");
  const double k_continuum = scenarios::continuum_k(options.dim, sigma, rho0, res.tension_h);

  engine::io::CsvTable runs({"run", "k", "k_over_continuum", "sigma_effective", "period_ms", "rayleigh_period_ms",
                             "period_error", "wall_time_s"});
  double k = k_continuum, period = 0, rayleigh = 0, error = 1.0;
  int run = 0;
  for (; run < 4 && std::abs(error) > 0.005; ++run) {
    const CaseResult result = run_case(options, "oscillation", fmt::format("run{}", run),
                                       {{"sigma", format_number(sigma)}, {"k", fmt::format("{:.10g}", k)}});
    if (result.exit_code != 0) throw std::runtime_error("oscillation run failed: " + result.summary.value("failure", ""));
    const auto& o = result.summary["oscillation"];
    const double sigma_effective = o["sigma_effective_N_per_m"].get<double>();
    period = o["period_ms"].get<double>();
    rayleigh = o["rayleigh_period_ms"].get<double>();
    error = o["undamped_period_ms"].get<double>() / rayleigh - 1.0;
    runs.add_row({static_cast<double>(run), k, k / k_continuum, sigma_effective, period, rayleigh, error,
                  result.summary["wall_time_s"].get<double>()});
    if (std::abs(error) > 0.005) k *= sigma / sigma_effective;
  }
  runs.write(options.out / "calibration.csv");
  const double ratio = k / k_continuum;
  nlohmann::json summary = {
      {"dim", options.dim}, {"kernel", kernels::to_string(res.kernel)}, {"h_over_dx", res.h_over_dx},
      {"tension_h_factor", res.tension_h_factor}, {"dx", res.dx}, {"sigma", sigma},
      {"k_continuum", k_continuum}, {"k_calibrated", k}, {"k_ratio", ratio}, {"k_paper", paper_k},
      {"final_period_error", error}, {"runs", run}, {"converged", std::abs(error) <= 0.005},
  };
  engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  fmt::print("{}", runs.text());
  fmt::print("sigma {} N/m, {}D, kernel {}, h/dx {}, h~/h {}, dx {} m:\n"
             "  continuum k  {:.5g} m^5/(kg s^2)   (sigma = C_D k rho0^2 h~, MODEL.md fact 3)\n"
             "  calibrated k {:.5g} m^5/(kg s^2)   ({:.3f} x continuum; period within {:.2f}% of Rayleigh's)\n"
             "  paper's k    {:.5g}                (units and h/dx unstated; not an input)\n",
             sigma, options.dim, kernels::to_string(res.kernel), res.h_over_dx, res.tension_h_factor, res.dx,
             k_continuum, k, ratio, 100 * std::abs(error), paper_k);
  if (write_table) {
    const std::string key = fmt::format("{},{},{},{},", options.dim, kernels::to_string(res.kernel),
                                        format_number(res.h_over_dx), format_number(res.tension_h_factor));
    const std::string row = key + fmt::format("{:.6f},{},{},{},{:.4f},{:.4f},{}", ratio, format_number(sigma),
                                              format_number(res.dx), format_number(0.5 * params.real("d0")), period,
                                              rayleigh, today());
    const std::filesystem::path table = std::filesystem::path(SPHDROP_SOURCE_DIR) / "scenarios" / "tension_calibration.csv";
    replace_table_row(table, key, row);
    fmt::print("wrote {} (rebuild to use it)\n", table.string());
  }
  return std::abs(error) <= 0.005 ? 0 : 3;
}

}  // namespace sph::studies
