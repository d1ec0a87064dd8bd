// The curve fits behind the oscillation and Laplace measurements (scenarios/probes/fit.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "scenarios/probes/fit.hpp"

using namespace sph::scenarios;

TEST_CASE("damped cosine fit recovers frequency and damping from a noisy, drifting signal") {
  // A signal like a drop's deformation: 5% amplitude, 9.4 ms period, damping 100 /s, a slowly
  // decaying offset, and noise of 5% of the amplitude.
  const double omega = 2 * M_PI / 9.4e-3, beta = 100.0;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.0025);
  std::vector<double> t, y;
  for (int k = 0; k < 160; ++k) {
    const double tk = k * 28e-3 / 160;
    t.push_back(tk);
    y.push_back(0.001 + std::exp(-beta * tk) * (0.012 + 0.05 * std::cos(omega * tk - 1.4)) + noise(rng));
  }
  const DampedCosine fit = fit_damped_cosine(t, y, 0.2 * omega, 5 * omega);
  // With 160 samples over three periods the frequency is determined to a few 1e-3: 0.5% is the
  // bound; the 3% the calibration must meet is six times wider.
  CHECK(fit.omega == doctest::Approx(omega).epsilon(0.005));
  CHECK(fit.damping == doctest::Approx(beta).epsilon(0.05));
  CHECK(fit.amplitude == doctest::Approx(0.05).epsilon(0.05));
  CHECK(fit.r_squared > 0.95);
}

TEST_CASE("straight-line fit") {
  const std::vector<double> x{1, 2, 3, 4}, y{3.1, 4.9, 7.1, 8.9};
  const Line line = fit_line(x, y);
  CHECK(line.slope == doctest::Approx(1.96).epsilon(1e-9));
  CHECK(line.intercept == doctest::Approx(1.1).epsilon(1e-9));
  CHECK(line.r_squared > 0.99);
  CHECK_THROWS(fit_line({1.0}, {2.0}));
}
