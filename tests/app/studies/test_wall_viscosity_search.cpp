// The search of `calibrate wall-viscosity` and of Table 1 (search_wall_viscosity in
// app/studies/impact_cases.cpp) on synthetic φ_max(log10 ν'), no simulations: a monotone one, one
// with its maximum between two decades (as measured at We 20–27.5, docs/impact-and-table1.md), a
// target above the maximum and one below φ_max even at ν' = 10 m²/s.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "app/studies/impact_cases.hpp"

using sph::app::studies::search_wall_viscosity;
using sph::app::studies::WallViscosityFit;

namespace {
constexpr double tolerance = 0.004;  // what both callers use

// A φ_max(log10 ν') that records where it was evaluated.
struct Probe {
  std::function<double(double)> phi;
  std::vector<double> at;
  double operator()(double x) {
    at.push_back(x);
    return phi(x);
  }
  bool none_twice() const { return std::set<double>(at.begin(), at.end()).size() == at.size(); }
};

WallViscosityFit search(Probe& probe, double target, int max_runs = 9) {
  return search_wall_viscosity([&](double x) { return probe(x); }, target, tolerance, max_runs);
}

// The search as it was before the maximum came first (commit 02a53f9, fit_wall_viscosity): its
// number of evaluations, to compare the new search's cost with on a monotone φ_max.
int old_search_runs(const std::function<double(double)>& phi, double target, int max_runs = 9) {
  int runs = 0;
  auto f = [&](double x) { return ++runs, phi(x) - target; };
  double lo = -4.0, hi = -1.0;
  double f_lo = f(lo);
  if (std::abs(f_lo) <= tolerance) return runs;
  std::optional<double> known_hi;
  while (f_lo < 0 && lo > -7.0) known_hi = f_lo, hi = lo, lo -= 1.0, f_lo = f(lo);
  if (f_lo < 0) return runs;
  double f_hi = known_hi ? *known_hi : f(hi);
  while (f_hi > 0 && hi < 1.0) lo = hi, f_lo = f_hi, hi += 1.0, f_hi = f(hi);
  if (f_hi > 0 || std::abs(f_hi) <= tolerance) return runs;
  int side = 0;
  while (runs < max_runs) {
    const double u = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    const double fu = f(u);
    if (std::abs(fu) <= tolerance || hi - lo < 0.01) return runs;
    if (fu > 0) {
      lo = u, f_lo = fu;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = u, f_hi = fu;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  return runs;
}

// Monotone decreasing: 1.75 with no friction, 1.25 with much, the fall centred on 3e-3 m²/s.
double monotone(double x) { return 1.25 + 0.5 / (1.0 + std::exp(1.2 * (x + 2.5))); }

// One maximum, 1.62 at log10 ν' = −4.5, between two decades: a gentle rise on the low side and a
// steep fall on the high side (C¹ at the top). Decades: 1.395 (1e-6), 1.595 (1e-5), 1.545 (1e-4).
double peaked(double x) {
  const double d = x + 4.5;
  return 1.62 - (d < 0 ? 0.1 : 0.3) * d * d;
}

// Where φ_max = target on each side of peaked's maximum.
double peaked_root(double target, bool high) {
  const double d = std::sqrt((1.62 - target) / (high ? 0.3 : 0.1));
  return high ? -4.5 + d : -4.5 - d;
}
}  // namespace

TEST_CASE("wall viscosity search: a monotone phi_max, root found at no more cost than the old search") {
  for (const double target : {1.30, 1.50, 1.70}) {
    CAPTURE(target);
    Probe probe{monotone, {}};
    const WallViscosityFit fit = search(probe, target);
    INFO(fit.verdict);
    CHECK(fit.converged);
    CHECK(std::abs(fit.phi_max - target) <= tolerance);
    CHECK(std::abs(monotone(std::log10(fit.nu_wall)) - target) <= tolerance);
    CHECK(fit.target == target);
    CHECK(fit.runs.empty());  // the caller keeps the runs
    CHECK(probe.none_twice());
    const int old_runs = old_search_runs(monotone, target);
    MESSAGE("monotone, target " << target << ": " << probe.at.size() << " evaluations (old search " << old_runs << ")");
    CHECK(static_cast<int>(probe.at.size()) <= old_runs + 2);
    CHECK(probe.at.front() == -4.0);  // starts where the old bracket did
  }
}

TEST_CASE("wall viscosity search: a maximum between decades, root taken on the high-nu side") {
  // 1.61 lies below the maximum (1.62) but above every decade point: the old search, walking down
  // from 1e-4, finds nothing above the target and says "not reachable".
  const double target = 1.61;
  REQUIRE(old_search_runs(peaked, target) == 4);  // 1e-4 … 1e-7, then gave up
  Probe probe{peaked, {}};
  const WallViscosityFit fit = search(probe, target);
  INFO(fit.verdict);
  REQUIRE(fit.converged);
  CHECK(std::abs(fit.phi_max - target) <= tolerance);
  CHECK(fit.phi_max == doctest::Approx(peaked(std::log10(fit.nu_wall))));
  const double found = std::log10(fit.nu_wall);
  CHECK(found > -4.5);  // past the maximum
  CHECK(found == doctest::Approx(peaked_root(target, true)).epsilon(0.01));
  CHECK(std::abs(found - peaked_root(target, false)) > 0.3);  // not the low-side root at −4.82
  CHECK(probe.none_twice());
  MESSAGE("peaked, target " << target << ": " << probe.at.size() << " evaluations, log10 nu = " << found);
}

TEST_CASE("wall viscosity search: a point within tolerance on the rising side is not taken") {
  // The maximum at 1e-3 m²/s: 1e-4 gives 1.5, within tolerance of the target, but on the low
  // branch; the old search took it. The answer is the root past the maximum, near 1e-2.
  auto rising_then_falling = [](double x) { return 1.6 - 0.1 * (x + 3.0) * (x + 3.0); };
  const double target = 1.502;
  Probe probe{rising_then_falling, {}};
  const WallViscosityFit fit = search(probe, target);
  INFO(fit.verdict);
  REQUIRE(fit.converged);
  CHECK(std::abs(fit.phi_max - target) <= tolerance);
  const double found = std::log10(fit.nu_wall);
  CHECK(found > -3.0);
  CHECK(found == doctest::Approx(-3.0 + std::sqrt(0.98)).epsilon(0.02));
  CHECK(probe.none_twice());
  MESSAGE("rising side within tolerance: " << probe.at.size() << " evaluations, log10 nu = " << found);
}

TEST_CASE("wall viscosity search: a target above the maximum is not reachable, and the maximum is reported") {
  Probe probe{peaked, {}};
  const WallViscosityFit fit = search(probe, 1.70);
  INFO(fit.verdict);
  CHECK_FALSE(fit.converged);
  CHECK(fit.verdict.rfind("not reachable: the largest phi_max over nu_wall in [1e-7, 10]", 0) == 0);
  CHECK(fit.phi_max > 1.61);  // near the true 1.62, not the 1.395 … 1.595 of the decades
  CHECK(fit.phi_max <= 1.62);
  CHECK(fit.phi_max == doctest::Approx(peaked(std::log10(fit.nu_wall))));
  CHECK(std::abs(std::log10(fit.nu_wall) - -4.5) < 0.3);
  CHECK(fit.verdict.find(fmt::format("{:.4f}", fit.phi_max)) != std::string::npos);
  CHECK(fit.verdict.find("< target 1.7000") != std::string::npos);
  CHECK(probe.none_twice());
  CHECK(probe.at.size() <= 6);
  MESSAGE("peaked, target 1.70: " << probe.at.size() << " evaluations; " << fit.verdict);
}

TEST_CASE("wall viscosity search: the We 27.5 measurements, target above their maximum") {
  // φ_max at h/dx = 2 (docs/impact-and-table1.md), interpolated linearly in log10 ν'.
  const std::vector<std::pair<double, double>> measured{{-7, 1.571}, {-6, 1.577}, {-5, 1.589}, {-4, 1.608},
                                                         {-3, 1.567}, {std::log10(0.048), 1.452}, {1, 1.30}};
  auto we27 = [&](double x) {
    for (std::size_t i = 1; i < measured.size(); ++i)
      if (x <= measured[i].first) {
        const auto [x0, y0] = measured[i - 1];
        const auto [x1, y1] = measured[i];
        return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
      }
    return measured.back().second;
  };
  Probe probe{we27, {}};
  const WallViscosityFit fit = search(probe, 1.756);
  INFO(fit.verdict);
  CHECK_FALSE(fit.converged);
  CHECK(fit.verdict.rfind("not reachable", 0) == 0);
  CHECK(fit.phi_max == doctest::Approx(1.608).epsilon(0.003));
  CHECK(std::abs(std::log10(fit.nu_wall) - -4.0) < 0.3);
  CHECK(probe.none_twice());
  MESSAGE("We 27.5, target 1.756: " << probe.at.size() << " evaluations; " << fit.verdict);
}

TEST_CASE("wall viscosity search: friction saturates when even nu = 10 spreads too far") {
  auto flat = [](double x) { return 1.5 - 0.01 * (x + 4.0); };  // 1.45 at 10 m²/s
  Probe probe{flat, {}};
  const WallViscosityFit fit = search(probe, 1.30);
  INFO(fit.verdict);
  CHECK_FALSE(fit.converged);
  CHECK(fit.verdict.rfind("friction saturates: nu_wall = 10 m^2/s still spreads to phi_max = 1.4500", 0) == 0);
  CHECK(fit.nu_wall == doctest::Approx(10.0));
  CHECK(fit.phi_max == doctest::Approx(1.45));
  CHECK(probe.at == std::vector<double>{-4.0, -1.0, 0.0, 1.0});  // as the old search
  CHECK(old_search_runs(flat, 1.30) == 4);
}

TEST_CASE("wall viscosity search: max_runs bounds the evaluations") {
  Probe probe{peaked, {}};
  const WallViscosityFit fit = search(probe, 1.61, 3);
  INFO(fit.verdict);
  CHECK(probe.at.size() == 3);
  CHECK_FALSE(fit.converged);
  CHECK(fit.verdict.rfind("not converged in 3 runs", 0) == 0);
  CHECK(fit.phi_max == doctest::Approx(1.595));  // the largest of the three decades
}
