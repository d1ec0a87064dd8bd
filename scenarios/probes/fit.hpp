#pragma once
// Curve fits the probes use: a damped cosine (oscillation period and damping, robust to
// particle noise where counting zero crossings is not) and polynomials (a straight line, the
// Table 1 sweep's parabola), by one Eigen least-squares solve.
#include <vector>

namespace sph::scenarios {

struct DampedCosine {
  // c + e^{−βt} (d + a cos(ωt + φ)); β, ω in 1/s. The decaying offset d absorbs a drop's slow
  // relaxation towards round, which otherwise biases ω (measured: by 2-3% in 3D).
  double offset, decaying_offset, amplitude, damping, omega, phase;
  double rms_residual;                              // of the fit
  double r_squared;
  double value(double t) const;
};

// Least-squares fit of c + e^{−βt} (d + A cos ωt + B sin ωt) to (t, y). The model is linear in c,
// d, A, B: they are solved exactly for each (ω, β), which are found by a grid search over
// [omega_min, omega_max] × [0, omega_max/2] and then refined by shrinking-step coordinate search.
DampedCosine fit_damped_cosine(const std::vector<double>& t, const std::vector<double>& y, double omega_min,
                               double omega_max);

// y ≈ c[0] + c[1] x + … + c[degree] x^degree by least squares (Eigen's column-pivoting QR), with
// the fit's R² (1 where y does not vary).
struct Polynomial {
  std::vector<double> c;
  double r_squared;
};
Polynomial fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, int degree);

struct Line {
  double intercept, slope, r_squared;
};
Line fit_line(const std::vector<double>& x, const std::vector<double>& y);  // fit_polynomial of degree 1

}  // namespace sph::scenarios
