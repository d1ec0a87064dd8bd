// The calibration tables at run time (scenarios/calibrations.cpp): the user's rows before the
// shipped ones, and --write's row replacing the user's row of the same configuration.
#include <doctest/doctest.h>

#include <fstream>

#include "engine/io/csv.hpp"
#include "scenarios/calibrations.hpp"
#include "scenarios/tension.hpp"
#include "support/command.hpp"

using namespace sph;

namespace {
const scenarios::CalibrationKey key3{3, kernels::KernelKind::QuinticMod, 2.0, 1.8};
const scenarios::CalibrationKey key2{2, kernels::KernelKind::QuinticMod, 2.0, 1.8};
const std::string header = "dim,kernel,h_over_dx,tension_h_factor,k_ratio,sigma_target,dx,radius,period_ms,rayleigh_period_ms,date";

std::vector<std::string> tension_row(const std::string& h_over_dx, const std::string& ratio) {
  return {"3", "quintic-mod", h_over_dx, "1.8", ratio, "0.072", "0.0001", "0.00109", "9.4", "9.42", "2026-12-15"};
}

// A fresh user folder for the test's duration; the environment's (an empty folder) afterwards.
struct UserFolder {
  std::filesystem::path dir = test::scratch_folder("user-calibrations");
  UserFolder() {
    std::filesystem::create_directories(dir);
    scenarios::set_user_calibrations(dir);
  }
  ~UserFolder() {
    scenarios::set_user_calibrations("");
    std::filesystem::remove_all(dir);
  }
};
}  // namespace

TEST_CASE("the shipped tension table gives the calibrated ratios of data/calibrations/") {
  CHECK(scenarios::calibration_ratio(key3) == 1.421454);
  CHECK(scenarios::calibration_ratio(key2) == 1.428043);
  CHECK_FALSE(scenarios::calibration_ratio({3, kernels::KernelKind::Cubic, 2.0, 1.8}).has_value());
}

TEST_CASE("a user's row overrides the shipped row of its configuration, and the shipped rows fill in the rest") {
  UserFolder user;
  std::ofstream(user.dir / "tension_calibration.csv") << header << "\n3,quintic-mod,2,1.8,2.5,0.072,0.0001,0.00109,9.4,9.42,2026-12-15\n";
  CHECK(scenarios::calibration_ratio(key3) == 2.5);
  CHECK(scenarios::calibration_ratio(key2) == 1.428043);
}

TEST_CASE("--write's row replaces the user's row of the same configuration and keeps the others") {
  UserFolder user;
  const auto path = scenarios::write_calibration_row("tension_calibration.csv", tension_row("2", "2.000000"), 4);
  CHECK(path == user.dir / "tension_calibration.csv");
  scenarios::write_calibration_row("tension_calibration.csv", tension_row("1.5", "1.100000"), 4);
  scenarios::write_calibration_row("tension_calibration.csv", tension_row("2", "3.000000"), 4);
  const auto table = engine::io::read_csv(path);
  CHECK(engine::io::csv_line(table.header) == header);  // the shipped header
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[0] == tension_row("1.5", "1.100000"));
  CHECK(table.rows[1] == tension_row("2", "3.000000"));
  CHECK(scenarios::calibration_ratio(key3) == 3.0);
}

TEST_CASE("a user's table with other columns is refused, naming the file") {
  UserFolder user;
  std::ofstream(user.dir / "tension_calibration.csv") << "dim,kernel,ratio\n3,quintic-mod,2\n";
  CHECK_THROWS_WITH(scenarios::calibration_ratio(key3),
                    doctest::Contains(((user.dir / "tension_calibration.csv").string() + ": the header must start with").c_str()));
}
