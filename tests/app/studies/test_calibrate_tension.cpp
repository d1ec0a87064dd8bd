// `sphdrop calibrate tension --write` (app/studies/calibrate_tension.cpp): the ratio it finds is
// written into the user's calibration folder, not the source tree, and the next run reads it
// without a rebuild. A coarse 2D drop keeps it cheap.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "engine/io/csv.hpp"
#include "support/command.hpp"

using namespace sph;

namespace {
const std::string coarse = " --dim 2 --set dx=0.2e-3";

double k_of(const std::string& calibrations, const std::string& name) {
  return test::run_summary("run oscillation" + coarse + " --set steps=1 --calibrations " + calibrations, name)["params"]["k"].get<double>();
}
}  // namespace

TEST_CASE("calibrate tension --write takes effect on the next run without a rebuild") {
  const auto user = test::scratch_folder("written-calibrations"), out = test::scratch_folder("calibrate-tension");
  const double k_shipped = k_of(user.string(), "before-calibration");  // no user table yet: the shipped 1.428043

  const auto r = test::sphdrop("calibrate tension --sigma 0.072" + coarse + " --write --quiet --calibrations " +
                               user.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE((r.exit_code == 0 || r.exit_code == 3));  // 3: not within 0.5% in four runs; written all the same
  const auto table = engine::io::read_csv(user / "tension_calibration.csv");
  REQUIRE(table.rows.size() == 1);
  CHECK(table.rows[0][0] == "2");
  CHECK(table.rows[0][2] == "2");  // h/dx
  const double ratio = std::stod(table.rows[0][table.column("k_ratio")]);
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  CHECK(summary["k_ratio"].get<double>() == doctest::Approx(ratio).epsilon(1e-6));

  const double k_calibrated = k_of(user.string(), "after-calibration");
  // Relative comparisons: k is of order 1e-3, below doctest::Approx's absolute floor.
  const double k_continuum = summary["k_continuum"].get<double>();
  CHECK(k_calibrated / (ratio * k_continuum) == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(k_shipped / (1.428043 * k_continuum) == doctest::Approx(1.0).epsilon(1e-9));  // data/calibrations/
  CHECK(std::abs(k_calibrated / k_shipped - 1.0) > 1e-3);
  std::filesystem::remove_all(user);
  std::filesystem::remove_all(out);
}
