#include "table1.hpp"

#include <Eigen/Dense>
#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "impact_cases.hpp"

#ifndef SPHDROP_SOURCE_DIR
#define SPHDROP_SOURCE_DIR "."
#endif

namespace sph::studies {

namespace {
struct PaperRow {
  double we, v0_rounded, phi_experiment, phi_paper, nu_paper;
};

std::vector<PaperRow> read_table1() {
  const auto path = std::filesystem::path(SPHDROP_SOURCE_DIR) / "perf" / "data" / "table1.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::vector<PaperRow> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::vector<double> v;
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    if (v.size() == 5) rows.push_back({v[0], v[1], v[2], v[3], v[4]});
  }
  return rows;
}

struct Parabola {
  double a, b, c, r_squared;  // ν' = a + b v0 + c v0²
};

Parabola fit_parabola(const std::vector<double>& x, const std::vector<double>& y) {
  Eigen::MatrixXd A(x.size(), 3);
  Eigen::VectorXd b(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) A.row(k) << 1.0, x[k], x[k] * x[k], b[k] = y[k];
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  const double mean = b.mean();
  const double total = (b.array() - mean).square().sum(), residual = (A * c - b).squaredNorm();
  return {c[0], c[1], c[2], total > 0 ? 1.0 - residual / total : 1.0};
}
}  // namespace

int sweep_table1(const StudyOptions& options) {
  check_study(options, "impact");
  const auto paper = read_table1();
  const double rho = 1000.0, sigma = 0.072, d0 = 2.18e-3;  // the table's fluid and drop
  const Overrides until_phi_max{{"run_until", "phi_max"}, {"frame_every", "0"}};
  engine::io::CsvTable table({"We", "v0_m_per_s", "phi_max_experiment", "phi_max_paper", "nu_wall_paper",
                              "phi_max_sphdrop_paper_nu", "error_paper_nu", "phi_max_sphdrop_calibrated",
                              "error_calibrated", "nu_wall_calibrated", "verdict"});
  std::vector<double> v0s, calibrated;
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : paper) {
    const double v0 = std::sqrt(row.we * sigma / (rho * d0));
    const std::string tag = fmt::format("We{:.2f}", row.we);
    Overrides base = until_phi_max;
    base.emplace_back("v0", fmt::format("{:.6g}", v0));
    base.emplace_back("d0", format_number(d0));
    base.emplace_back("sigma", format_number(sigma));
    Overrides with_paper_nu = base;
    with_paper_nu.emplace_back("nu_wall", format_number(row.nu_paper));
    const ImpactOutcome at_paper = run_impact(options, tag + "_paper_nu", with_paper_nu);
    const WallViscosityFit fit = fit_wall_viscosity(options, row.phi_experiment, 0.004, base, tag + "_fit_");
    write_runs(fit.runs, options.out / (tag + "_fit_runs.csv"));
    const double error_paper = at_paper.phi_max / row.phi_experiment - 1.0;
    const double error_fit = fit.phi_max / row.phi_experiment - 1.0;
    table.add_text_row({format_number(row.we), format_number(v0), format_number(row.phi_experiment),
                        format_number(row.phi_paper), format_number(row.nu_paper), format_number(at_paper.phi_max),
                        format_number(error_paper), format_number(fit.phi_max), format_number(error_fit),
                        format_number(fit.nu_wall), "\"" + fit.verdict + "\""});
    rows.push_back({{"We", row.we}, {"v0", v0}, {"phi_max_experiment", row.phi_experiment},
                    {"phi_max_sphdrop_paper_nu", at_paper.phi_max}, {"phi_max_sphdrop_calibrated", fit.phi_max},
                    {"nu_wall_calibrated", fit.nu_wall}, {"converged", fit.converged}, {"verdict", fit.verdict}});
    if (fit.converged) v0s.push_back(v0), calibrated.push_back(fit.nu_wall);
  }
  table.write(options.out / "table1.csv");
  nlohmann::json summary = {{"rows", rows}};
  if (v0s.size() >= 3) {
    const Parabola p = fit_parabola(v0s, calibrated);
    summary["fig5_parabola"] = {{"a", p.a}, {"b", p.b}, {"c", p.c}, {"r_squared", p.r_squared},
                                {"form", "nu_wall = a + b v0 + c v0^2 (m^2/s, v0 in m/s)"}};
    std::vector<double> paper_v0, paper_nu;
    for (const auto& row : paper) paper_v0.push_back(std::sqrt(row.we * sigma / (rho * d0))), paper_nu.push_back(row.nu_paper);
    const Parabola q = fit_parabola(paper_v0, paper_nu);
    summary["fig5_parabola_paper"] = {{"a", q.a}, {"b", q.b}, {"c", q.c}, {"r_squared", q.r_squared}};
    fmt::print("Fig. 5: calibrated nu' = {:.4g} + {:.4g} v0 + {:.4g} v0^2 (R^2 = {:.3f}); the paper's: "
               "{:.4g} + {:.4g} v0 + {:.4g} v0^2 (R^2 = {:.3f})\n", p.a, p.b, p.c, p.r_squared, q.a, q.b, q.c, q.r_squared);
  }
  engine::io::write_atomically(options.out / "summary.json", summary.dump(2) + "\n");
  fmt::print("{}", table.text());
  make_plot("plot_table1.py", {options.out.string()});
  return 0;
}

}  // namespace sph::studies
