// The surface tension as users specify it, σ → k through the calibration table
// (scenarios/tension.cpp), measured by the oscillation and laplace scenes at a coarse 2D
// resolution, dx = 0.08 mm (twice the spacing the table was calibrated at).
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {
nlohmann::json run(const std::string& args) { return sph::test::run_summary(args, "tension"); }
}  // namespace

TEST_CASE("oscillation: a coarse 2D drop's mode-2 period is Rayleigh's with the calibrated k") {
  const auto s = run("run oscillation --dim 2 --set dx=0.08e-3");
  const auto& o = s["oscillation"];
  MESSAGE("period " << o["period_ms"] << " ms, Rayleigh " << o["rayleigh_period_ms"] << " ms, fit R² " << o["fit_r_squared"]);
  // Rayleigh: T = 2π / √(6σ/(ρR³)) = 10.88 ms for R = 1.09 mm. Calibrated at dx = 0.04 mm to
  // 0.3%; at twice the spacing it comes out 2.7% long (measured), and repeated runs scatter by
  // about 1.5%: 4.5% is the bound. Without calibration (the continuum k) it is 19% long.
  CHECK(std::abs(o["period_error"].get<double>()) < 0.045);
  CHECK(o["fit_r_squared"].get<double>() > 0.9);
}

TEST_CASE("laplace: coarse 2D drops' pressure jumps follow σ/R") {
  // Damped to static equilibrium, as the README measures it: undamped, the drops ring acoustically.
  const auto s = run("run laplace --dim 2 --set dx=0.08e-3 --set damping_rate=2500");
  const auto& l = s["laplace"];
  MESSAGE("sigma_effective " << l["sigma_effective_N_per_m"] << " N/m (local p - k rho~^2: "
                             << l["local_sigma_effective_N_per_m"] << "), intercept " << l["fit_intercept_Pa"]
                             << " Pa, R² " << l["fit_r_squared"]);
  // Four drops of 1.1 to 2.5 mm: the jump must fall as 1/R (a straight line in 1/R, R² > 0.95).
  CHECK(l["fit_r_squared"].get<double>() > 0.95);
  // Its slope is σ. With the virial pressure it comes out 9.0% high at this spacing (measured;
  // 5.9% at dx = 0.04 mm, 6.2% low undamped): ±15% is the bound. A cohesion of the wrong size
  // (k off by 2) or sign falls far outside.
  CHECK(std::abs(l["sigma_error"].get<double>()) < 0.15);
  // A flat surface carries no jump: the fit's intercept (−1.8 Pa measured; +27 Pa for the local
  // sum p − kρ̃², whose kernel-sum error scales with the 3 kPa background; +6 Pa undamped) must
  // stay below a quarter of the smallest jump (σ/R = 29 Pa for R = 2.5 mm).
  CHECK(std::abs(l["fit_intercept_Pa"].get<double>()) < 7.2);
}
