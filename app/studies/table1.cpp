#include "table1.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "impact_cases.hpp"
#include "scenarios/data_folder.hpp"
#include "scenarios/probes/fit.hpp"

namespace sph::app::studies {

namespace {
struct PaperRow {
  double we, v0_rounded, phi_experiment, phi_paper, nu_paper;
};

std::vector<PaperRow> read_table1() {
  const engine::io::CsvRows table = engine::io::read_csv(scenarios::data_folder() / "experiment" / "table1.csv");
  std::vector<PaperRow> rows;
  for (const auto& c : table.rows)
    if (c.size() == 5) rows.push_back({std::stod(c[0]), std::stod(c[1]), std::stod(c[2]), std::stod(c[3]), std::stod(c[4])});
  return rows;
}

struct Parabola {
  double a, b, c, r_squared;  // ν' = a + b v0 + c v0²
};

Parabola fit_parabola(const std::vector<double>& x, const std::vector<double>& y) {
  const scenarios::Polynomial p = scenarios::fit_polynomial(x, y, 2);
  return {p.c[0], p.c[1], p.c[2], p.r_squared};
}

// One ν' for every row (issue 16's column): each row's φ_max(ν') interpolated linearly on log ν'
// between the runs it made (the paper's ν' and the calibration's), and the ν' of the smallest
// worst error over the range every row covers, searched on a grid of 1000 points. An estimate:
// `sphdrop run impact --set nu_wall=…` on each row checks it.
struct RowRuns {
  double phi_experiment;
  std::vector<std::pair<double, double>> log_nu_phi;  // sorted by log10 ν'
};

double interpolate(const std::vector<std::pair<double, double>>& xy, double x) {
  const auto hi = std::lower_bound(xy.begin(), xy.end(), std::pair{x, -1e300});
  if (hi == xy.begin()) return hi->second;
  const auto lo = hi - 1;
  if (hi == xy.end()) return lo->second;
  return lo->second + (hi->second - lo->second) * (x - lo->first) / (hi->first - lo->first);
}

nlohmann::json one_wall_viscosity(std::vector<RowRuns> rows) {
  double from = -1e300, to = 1e300;
  for (auto& r : rows) {
    std::sort(r.log_nu_phi.begin(), r.log_nu_phi.end());
    from = std::max(from, r.log_nu_phi.front().first), to = std::min(to, r.log_nu_phi.back().first);
  }
  if (rows.empty() || from > to) return nullptr;
  auto errors_at = [&](double x) {
    std::vector<double> e;
    for (const auto& r : rows) e.push_back(interpolate(r.log_nu_phi, x) / r.phi_experiment - 1.0);
    return e;
  };
  auto worst = [](const std::vector<double>& e) {
    double w = 0.0;
    for (double v : e) w = std::max(w, std::abs(v));
    return w;
  };
  double best = from, smallest = worst(errors_at(from));
  for (int k = 1; k <= 1000; ++k) {
    const double x = from + (to - from) * k / 1000.0, w = worst(errors_at(x));
    if (w < smallest) best = x, smallest = w;
  }
  const std::vector<double> e = errors_at(best);
  return {{"nu_wall", std::pow(10.0, best)}, {"errors", e}, {"worst_error", worst(e)},
          {"method", "interpolated on log nu' between each row's runs; an estimate"}};
}

constexpr double rho = 1000.0, sigma = 0.072, d0 = 2.18e-3;  // the table's fluid and drop

double impact_speed(double we) { return std::sqrt(we * sigma / (rho * d0)); }

class Table1 final : public Study {
 public:
  std::string name() const override { return "table1"; }

  std::vector<Unit> units(const StudyOptions&) const override {
    std::vector<Unit> units;
    for (const auto& row : read_table1()) {
      Overrides base{{"run_until", "phi_max"}, {"frame_every", "0"}, {"v0", fmt::format("{:.6g}", impact_speed(row.we))},
                     {"d0", format_number(d0)}, {"sigma", format_number(sigma)}};
      units.push_back({fmt::format("We{:.2f}", row.we),
                       {{"We", row.we}, {"phi_experiment", row.phi_experiment}, {"phi_paper", row.phi_paper},
                        {"nu_paper", row.nu_paper}, {"overrides", overrides_json(base)}}});
    }
    return units;
  }

  // A row: the impact at the paper's ν', then the calibration of ν' to the experiment's φ_max
  // (a sequence of runs, each chosen from the last, so it stays one unit).
  void run(const StudyOptions& options, const Unit& unit) const override {
    StudyOptions o = options;
    o.out = options.out / unit.name;
    const Overrides base = overrides_of(unit.spec);
    Overrides with_paper_nu = base;
    with_paper_nu.emplace_back("nu_wall", format_number(unit.spec["nu_paper"].get<double>()));
    const ImpactOutcome at_paper = run_impact(o, "paper_nu", with_paper_nu);
    const WallViscosityFit fit = fit_wall_viscosity(o, unit.spec["phi_experiment"].get<double>(), 0.004, base, "fit_");
    write_runs(fit.runs, o.out / "fit_runs.csv");
    const nlohmann::json summary = {{"phi_max_sphdrop_paper_nu", at_paper.phi_max}, {"phi_max_sphdrop_calibrated", fit.phi_max},
                                    {"nu_wall_calibrated", fit.nu_wall}, {"converged", fit.converged},
                                    {"verdict", fit.verdict}, {"runs", outcomes_json(fit.runs)}};
    engine::io::write_atomically(o.out / "summary.json", summary.dump(2) + "\n");
  }

  int collect(const StudyOptions& options, const std::vector<UnitResult>& results) const override {
    engine::io::CsvTable table({"We", "v0_m_per_s", "phi_max_experiment", "phi_max_paper", "nu_wall_paper",
                                "phi_max_sphdrop_paper_nu", "error_paper_nu", "phi_max_sphdrop_calibrated",
                                "error_calibrated", "nu_wall_calibrated", "verdict"});
    std::vector<double> v0s, calibrated, paper_v0, paper_nu;
    std::vector<RowRuns> runs;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [unit, folder, s] : results) {
      const auto& row = unit.spec;
      const double we = row["We"].get<double>(), v0 = impact_speed(we), phi_experiment = row["phi_experiment"].get<double>();
      const double at_paper = s["phi_max_sphdrop_paper_nu"].get<double>(), fit_phi = s["phi_max_sphdrop_calibrated"].get<double>();
      const double fit_nu = s["nu_wall_calibrated"].get<double>();
      const std::string verdict = s["verdict"].get<std::string>();
      table.add_text_row({format_number(we), format_number(v0), format_number(phi_experiment),
                          format_number(row["phi_paper"].get<double>()), format_number(row["nu_paper"].get<double>()),
                          format_number(at_paper), format_number(at_paper / phi_experiment - 1.0), format_number(fit_phi),
                          format_number(fit_phi / phi_experiment - 1.0), format_number(fit_nu), verdict});
      rows.push_back({{"We", we}, {"v0", v0}, {"phi_max_experiment", phi_experiment}, {"phi_max_sphdrop_paper_nu", at_paper},
                      {"phi_max_sphdrop_calibrated", fit_phi}, {"nu_wall_calibrated", fit_nu},
                      {"converged", s["converged"]}, {"verdict", verdict}});
      if (s["converged"].get<bool>()) v0s.push_back(v0), calibrated.push_back(fit_nu);
      paper_v0.push_back(v0), paper_nu.push_back(row["nu_paper"].get<double>());
      RowRuns r{phi_experiment, {{std::log10(row["nu_paper"].get<double>()), at_paper}}};
      for (const auto& run : s["runs"])
        r.log_nu_phi.emplace_back(std::log10(run["nu_wall"].get<double>()), run["phi_max"].get<double>());
      runs.push_back(std::move(r));
    }
    table.write(options.out / "table1.csv");
    nlohmann::json summary = {{"rows", rows}};
    if (v0s.size() >= 3) {
      const Parabola p = fit_parabola(v0s, calibrated);
      summary["fig5_parabola"] = {{"a", p.a}, {"b", p.b}, {"c", p.c}, {"r_squared", p.r_squared},
                                  {"form", "nu_wall = a + b v0 + c v0^2 (m^2/s, v0 in m/s)"}};
      const Parabola q = fit_parabola(paper_v0, paper_nu);
      summary["fig5_parabola_paper"] = {{"a", q.a}, {"b", q.b}, {"c", q.c}, {"r_squared", q.r_squared}};
      fmt::print("Fig. 5: calibrated nu' = {:.4g} + {:.4g} v0 + {:.4g} v0^2 (R^2 = {:.3f}); the paper's: "
                 "{:.4g} + {:.4g} v0 + {:.4g} v0^2 (R^2 = {:.3f})\n", p.a, p.b, p.c, p.r_squared, q.a, q.b, q.c, q.r_squared);
    }
    summary["one_nu_wall_estimate"] = one_wall_viscosity(runs);
    if (!summary["one_nu_wall_estimate"].is_null())
      fmt::print("One nu' for every row (estimate): {:.3g} m^2/s, worst error {:.1f}%\n",
                 summary["one_nu_wall_estimate"]["nu_wall"].get<double>(),
                 100.0 * summary["one_nu_wall_estimate"]["worst_error"].get<double>());
    engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
    fmt::print("{}", table.text());
    make_plot("plot_table1.py", {options.out.string()});
    return 0;
  }
};
}  // namespace

const Study& table1_study() {
  static const Table1 study;
  return study;
}

}  // namespace sph::app::studies
