#include "wall_viscosity.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "impact_cases.hpp"
#include "scenarios/calibrations.hpp"
#include "scenarios/parameters.hpp"
#include "scenarios/wall_calibration.hpp"

#include <fstream>

namespace sph::app::studies {

namespace {
// φ_max is found to 0.3% of the experiment's 1.30: a third of the 1% Table 1 asks for.
constexpr double phi_tolerance = 0.004;
const Overrides until_phi_max{{"run_until", "phi_max"}, {"frame_every", "0"}};

// One unit: the calibration is a sequence of runs, each chosen from the last.
class WallViscosityCalibration final : public Study {
 public:
  std::string name() const override { return "calibrate-wall-viscosity"; }

  std::vector<Unit> units(const StudyOptions& options) const override {
    const double target_phi = options.arguments.at("target_phi").get<double>();
    if (!(target_phi > 0.5 && target_phi < 10.0)) throw scenarios::BadInput("--target-phi must be in (0.5, 10)");
    return {{"calibration", nlohmann::json::object()}};
  }

  void run(const StudyOptions& options, const Unit& unit) const override {
    StudyOptions o = options;
    o.out = options.out / unit.name;
    const double target_phi = options.arguments["target_phi"].get<double>();
    const WallViscosityFit fit = fit_wall_viscosity(o, target_phi, phi_tolerance, until_phi_max, "");
    nlohmann::json summary = {{"target_phi_max", target_phi}, {"nu_wall", fit.nu_wall}, {"phi_max", fit.phi_max},
                              {"converged", fit.converged}, {"verdict", fit.verdict}, {"runs", outcomes_json(fit.runs)}};
    if (options.arguments["write"].get<bool>() && fit.converged) {
      Overrides paper = until_phi_max;
      paper.emplace_back("nu_wall", format_number(scenarios::paper_nu_wall));
      const ImpactOutcome at_paper = run_impact(o, "paper_nu", paper);
      std::ifstream in(o.out / at_paper.name / "summary.json");
      summary["paper_nu"] = {{"phi_max", at_paper.phi_max}, {"params", nlohmann::json::parse(in)["params"]}};
    }
    engine::io::write_atomically(o.out / "summary.json", summary.dump(2) + "\n");
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override {
    const nlohmann::json& s = results.front().summary;
    const auto runs = outcomes_of(s["runs"]);
    write_runs(runs, options.out / "wall_viscosity_calibration.csv");
    const nlohmann::json summary = {{"target_phi_max", s["target_phi_max"]}, {"nu_wall", s["nu_wall"]},
                                    {"phi_max", s["phi_max"]}, {"converged", s["converged"]},
                                    {"verdict", s["verdict"]}, {"runs", runs.size()}};
    engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
    fmt::print("{:<8} {:>14} {:>9} {:>12}\n", "run", "nu_wall m2/s", "phi_max", "t_phi_max ms");
    for (const auto& r : runs) fmt::print("{:<8} {:>14.5g} {:>9.4f} {:>12.2f}\n", r.name, r.nu_wall, r.phi_max, r.t_phi_max_ms);
    fmt::print("{}\n", s["verdict"].get<std::string>());
    if (s.contains("paper_nu")) write_calibration_row(options, s);
    return 0;
  }

 private:
  // Stores the calibrated ν' beside the paper's in the user's wall_viscosity_calibration.csv.
  static void write_calibration_row(const StudyOptions& options, const nlohmann::json& s) {
    const auto& params = s["paper_nu"]["params"];
    const double paper_phi = s["paper_nu"]["phi_max"].get<double>();
    const std::vector<std::string> row{
        std::to_string(options.dim), params["kernel"].get<std::string>(), format_number(params["h_over_dx"].get<double>()),
        format_number(params["dx"].get<double>()), format_number(params["d0"].get<double>()),
        format_number(params["v0"].get<double>()), format_number(s["target_phi_max"].get<double>()),
        format_number(s["nu_wall"].get<double>()), format_number(s["phi_max"].get<double>()), format_number(paper_phi),
        today()};
    const auto table = scenarios::write_calibration_row("wall_viscosity_calibration.csv", row, 6);
    fmt::print("the paper's nu' = {} m^2/s gives phi_max = {:.4f}; wrote {} (the next run with these calibrations "
               "uses it)\n", scenarios::paper_nu_wall, paper_phi, table.string());
  }
};

const std::vector<double> viscosities{1e-2, 1e-4, 1e-6};

// One unit a wall viscosity.
class WallViscosityStudy final : public Study {
 public:
  std::string name() const override { return "wall-viscosity"; }

  std::vector<Unit> units(const StudyOptions& options) const override {
    std::vector<Unit> units;
    for (double nu : viscosities) {
      Overrides o = until_phi_max;
      o.emplace_back("nu_wall", format_number(nu));
      units.push_back(run_unit_spec(fmt::format("nu_wall_{:g}", nu), "impact", options.dim, o));
    }
    return units;
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override;
};

int WallViscosityStudy::collect(const StudyOptions& options, const std::vector<UnitResult>& results) const {
  std::vector<ImpactOutcome> runs;
  for (const auto& r : results) runs.push_back(read_impact(r.folder, r.unit.name));
  // The curves on a common time axis: each run's φ linearly interpolated to the first run's
  // sample times (the runs' samples fall at slightly different times after their first contact).
  const auto& t = runs.front().t_ms;
  auto phi_at = [](const ImpactOutcome& r, double time) {
    const auto it = std::lower_bound(r.t_ms.begin(), r.t_ms.end(), time);
    if (it == r.t_ms.end()) return r.phi.back();
    if (it == r.t_ms.begin()) return r.phi.front();
    const std::size_t k = static_cast<std::size_t>(it - r.t_ms.begin());
    const double w = (time - r.t_ms[k - 1]) / (r.t_ms[k] - r.t_ms[k - 1]);
    return (1 - w) * r.phi[k - 1] + w * r.phi[k];
  };
  engine::io::CsvTable curves({"t_ms", "phi_nu_1e-2", "phi_nu_1e-4", "phi_nu_1e-6"});
  double max_gap_below_one = 0.0, t_first_one = 1e30;
  for (double time : t) {
    std::vector<double> row{time};
    bool all_below_one = true;
    for (const auto& r : runs) {
      row.push_back(phi_at(r, time));
      all_below_one = all_below_one && row.back() < 1.0;
    }
    curves.add_row(row);
    if (!all_below_one) t_first_one = std::min(t_first_one, time);
    if (all_below_one && time < t_first_one) {
      const auto [mn, mx] = std::minmax_element(row.begin() + 1, row.end());
      max_gap_below_one = std::max(max_gap_below_one, *mx - *mn);
    }
  }
  curves.write(options.out / "wall_viscosity.csv");

  // The paper's three claims, each decided by a number.
  const bool coincide = max_gap_below_one < 0.02;
  const bool ordered = runs[0].phi_max < runs[1].phi_max && runs[1].phi_max < runs[2].phi_max;
  double t_min = 1e30, t_max = 0, t_mean = 0;
  for (const auto& r : runs) t_min = std::min(t_min, r.t_phi_max_ms), t_max = std::max(t_max, r.t_phi_max_ms), t_mean += r.t_phi_max_ms / runs.size();
  const double t_spread = (t_max - t_min) / t_mean;
  const bool time_fixed = t_spread < 0.1;
  const std::vector<std::string> verdicts{
      fmt::format("1. curves coincide while phi < 1: {} (largest gap {:.4f} in phi before the first reaches 1 at "
                  "{:.2f} ms; holds if < 0.02)", coincide ? "holds" : "does not hold", max_gap_below_one, t_first_one),
      fmt::format("2. larger nu' gives smaller phi_max: {} (phi_max {:.4f}, {:.4f}, {:.4f} for nu' = 1e-2, 1e-4, "
                  "1e-6 m^2/s)", ordered ? "holds" : "does not hold", runs[0].phi_max, runs[1].phi_max, runs[2].phi_max),
      fmt::format("3. the time of phi_max barely moves: {} ({:.2f}, {:.2f}, {:.2f} ms: spread {:.1f}% of the mean; "
                  "holds if < 10%)", time_fixed ? "holds" : "does not hold", runs[0].t_phi_max_ms, runs[1].t_phi_max_ms,
                  runs[2].t_phi_max_ms, 100 * t_spread)};
  nlohmann::json summary = {{"verdicts", verdicts}, {"claims_hold", {coincide, ordered, time_fixed}}};
  for (const auto& r : runs)
    summary["runs"].push_back({{"nu_wall", r.nu_wall}, {"phi_max", r.phi_max}, {"t_phi_max_ms", r.t_phi_max_ms}});
  engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  for (const auto& v : verdicts) fmt::print("{}\n", v);
  make_plot("plot_wall_viscosity.py", {options.out.string()});
  return 0;
}
}  // namespace

const Study& wall_viscosity_calibration() {
  static const WallViscosityCalibration study;
  return study;
}

const Study& wall_viscosity_study() {
  static const WallViscosityStudy study;
  return study;
}

}  // namespace sph::app::studies
