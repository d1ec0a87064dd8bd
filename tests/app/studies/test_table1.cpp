// Table 1's tables (app/studies/table1.cpp's collect): from its units' results, without running
// them, table1.csv holds one row a Weber number with the errors against the experiment computed
// from the units' φ_max, the verdict text read back as written, and summary.json the Fig. 5
// parabolas through the calibrated ν' and the paper's, and the one ν' for every row.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "app/studies/study.hpp"
#include "engine/io/csv.hpp"
#include "support/command.hpp"

using namespace sph;

namespace {
// A collect into an emptied scratch folder, without progress output.
app::studies::StudyOptions quiet_options(const char* folder) {
  app::studies::StudyOptions options;
  options.out = test::scratch_folder(folder);
  options.quiet = true;
  std::filesystem::create_directories(options.out);
  return options;
}
}  // namespace

TEST_CASE("table1 collect: one row a unit, errors from the units' phi_max, the verdict as written, the Fig. 5 fit") {
  const app::studies::Study* study = app::studies::find_study("table1");
  REQUIRE(study);
  const app::studies::StudyOptions options = quiet_options("table1-collect");
  const auto units = study->units(options);
  REQUIRE(units.size() >= 3);
  // Each unit's result: φ_max 10 % above the experiment's at the paper's ν', 2 % below it
  // calibrated, at twice the paper's ν'.
  std::vector<app::studies::UnitResult> results;
  for (const auto& unit : units) {
    const double phi = unit.spec["phi_experiment"].get<double>(), nu = unit.spec["nu_paper"].get<double>();
    results.push_back({unit, options.out / unit.name,
                       {{"phi_max_sphdrop_paper_nu", 1.1 * phi}, {"phi_max_sphdrop_calibrated", 0.98 * phi},
                        {"nu_wall_calibrated", 2.0 * nu}, {"converged", true},
                        {"verdict", "converged, \"within\" 0.004"},
                        {"runs", {{{"nu_wall", 2.0 * nu}, {"phi_max", 0.98 * phi}}}}}});
  }
  REQUIRE(study->collect(options, results) == 0);

  const engine::io::CsvRows table = engine::io::read_csv(options.out / "table1.csv");
  REQUIRE(table.rows.size() == units.size());
  const auto cell = [&](std::size_t row, const char* column) { return table.rows[row][table.column(column)]; };
  for (std::size_t k = 0; k < units.size(); ++k) {
    CAPTURE(k);
    const double phi = units[k].spec["phi_experiment"].get<double>(), nu = units[k].spec["nu_paper"].get<double>();
    CHECK(std::stod(cell(k, "We")) == doctest::Approx(units[k].spec["We"].get<double>()).epsilon(1e-6));
    CHECK(std::stod(cell(k, "phi_max_experiment")) == doctest::Approx(phi).epsilon(1e-6));
    // format_number keeps 6 significant digits: the errors are 0.1 and −0.02 to that.
    CHECK(std::stod(cell(k, "error_paper_nu")) == doctest::Approx(0.1).epsilon(1e-5));
    CHECK(std::stod(cell(k, "error_calibrated")) == doctest::Approx(-0.02).epsilon(1e-5));
    CHECK(std::stod(cell(k, "nu_wall_calibrated")) == doctest::Approx(2.0 * nu).epsilon(1e-6));
    CHECK(cell(k, "verdict") == "converged, \"within\" 0.004");
  }
  // ν' calibrated = 2 ν' paper at every v0, so its parabola is the paper's doubled, as good a fit.
  std::ifstream in(options.out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  REQUIRE(summary.contains("fig5_parabola"));
  const auto& fit = summary["fig5_parabola"];
  const auto& paper = summary["fig5_parabola_paper"];
  for (const char* c : {"a", "b", "c"}) {
    CAPTURE(c);
    CHECK(fit[c].get<double>() == doctest::Approx(2.0 * paper[c].get<double>()).epsilon(1e-9));
  }
  CHECK(fit["r_squared"].get<double>() == doctest::Approx(paper["r_squared"].get<double>()).epsilon(1e-9));
  std::filesystem::remove_all(options.out);
}

TEST_CASE("table1 collect: the one nu' for every row is where the worst error is smallest") {
  const app::studies::Study* study = app::studies::find_study("table1");
  REQUIRE(study);
  const app::studies::StudyOptions options = quiet_options("table1-one-nu");
  const auto units = study->units(options);
  REQUIRE(units.size() == 5);
  // Every row's error falls linearly in log10 ν' with one slope, each shifted by s_k:
  // e_k = s_k − 0.05 (log10 ν' + 2). The worst |e_k| is smallest where the line's middle, the mean
  // of the largest and smallest shift (0 here), is zero: ν' = 1e-2, worst error 0.02.
  const double shift[] = {0.02, 0.0, -0.02, 0.01, -0.01};
  std::vector<app::studies::UnitResult> results;
  for (std::size_t k = 0; k < units.size(); ++k) {
    const double phi = units[k].spec["phi_experiment"].get<double>(), nu = units[k].spec["nu_paper"].get<double>();
    auto phi_at = [&](double nu_wall) { return phi * (1.0 + shift[k] - 0.05 * (std::log10(nu_wall) + 2.0)); };
    results.push_back({units[k], options.out / units[k].name,
                       {{"phi_max_sphdrop_paper_nu", phi_at(nu)}, {"phi_max_sphdrop_calibrated", phi},
                        {"nu_wall_calibrated", nu}, {"converged", true}, {"verdict", "converged"},
                        {"runs", {{{"nu_wall", 1e-4}, {"phi_max", phi_at(1e-4)}}, {{"nu_wall", 1.0}, {"phi_max", phi_at(1.0)}}}}}});
  }
  REQUIRE(study->collect(options, results) == 0);
  std::ifstream in(options.out / "summary.json");
  const auto one = nlohmann::json::parse(in)["one_nu_wall_estimate"];
  REQUIRE(one.is_object());
  // On a grid of 1000 steps over log10 ν' ∈ [−4, 0] the point −2 is a grid point.
  CHECK(one["nu_wall"].get<double>() == doctest::Approx(1e-2).epsilon(1e-9));
  CHECK(one["worst_error"].get<double>() == doctest::Approx(0.02).epsilon(1e-9));
  for (std::size_t k = 0; k < units.size(); ++k)
    CHECK(one["errors"][k].get<double>() == doctest::Approx(shift[k]).epsilon(1e-9));
  std::filesystem::remove_all(options.out);
}
