#include "fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph::scenarios {

double DampedCosine::value(double t) const {
  return offset + amplitude * std::exp(-damping * t) * std::cos(omega * t + phase);
}

namespace {
struct LinearPart {
  double c, A, B, sse;
};

LinearPart solve_linear(const std::vector<double>& t, const std::vector<double>& y, double omega, double beta) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double e = std::exp(-beta * t[k]);
    const Eigen::Vector3d basis(1.0, e * std::cos(omega * t[k]), e * std::sin(omega * t[k]));
    normal += basis * basis.transpose();
    rhs += basis * y[k];
  }
  const Eigen::Vector3d x = normal.ldlt().solve(rhs);
  double sse = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double e = std::exp(-beta * t[k]);
    const double r = y[k] - (x[0] + e * (x[1] * std::cos(omega * t[k]) + x[2] * std::sin(omega * t[k])));
    sse += r * r;
  }
  return {x[0], x[1], x[2], sse};
}
}  // namespace

DampedCosine fit_damped_cosine(const std::vector<double>& t, const std::vector<double>& y, double omega_min,
                               double omega_max) {
  if (t.size() != y.size() || t.size() < 8) throw std::invalid_argument("fit_damped_cosine: too few samples");
  double best_omega = omega_min, best_beta = 0.0, best = std::numeric_limits<double>::infinity();
  const int omega_steps = 400, beta_steps = 40;
  for (int i = 0; i <= omega_steps; ++i) {
    const double omega = omega_min * std::pow(omega_max / omega_min, static_cast<double>(i) / omega_steps);
    for (int j = 0; j <= beta_steps; ++j) {
      const double beta = 0.5 * omega * j * j / (beta_steps * beta_steps);  // denser near 0
      const double sse = solve_linear(t, y, omega, beta).sse;
      if (sse < best) best = sse, best_omega = omega, best_beta = beta;
    }
  }
  double step_omega = 0.02 * best_omega, step_beta = 0.02 * best_omega;
  for (int iteration = 0; iteration < 200 && step_omega > 1e-9 * best_omega; ++iteration) {
    bool improved = false;
    for (const auto [dw, db] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
      const double omega = best_omega + dw * step_omega, beta = std::max(0.0, best_beta + db * step_beta);
      const double sse = solve_linear(t, y, omega, beta).sse;
      if (sse < best) best = sse, best_omega = omega, best_beta = beta, improved = true;
    }
    if (!improved) step_omega *= 0.5, step_beta *= 0.5;
  }
  const LinearPart lin = solve_linear(t, y, best_omega, best_beta);
  double mean = 0.0, total = 0.0;
  for (double v : y) mean += v / y.size();
  for (double v : y) total += (v - mean) * (v - mean);
  DampedCosine fit;
  fit.offset = lin.c;
  fit.amplitude = std::hypot(lin.A, lin.B);
  fit.phase = std::atan2(-lin.B, lin.A);  // A cos + B sin = a cos(ωt + φ)
  fit.damping = best_beta;
  fit.omega = best_omega;
  fit.rms_residual = std::sqrt(lin.sse / y.size());
  fit.r_squared = total > 0 ? 1.0 - lin.sse / total : 0.0;
  return fit;
}

Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fit_line: too few points");
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k], syy += y[k] * y[k];
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double intercept = (sy - slope * sx) / n;
  const double ss_total = syy - sy * sy / n;
  double ss_res = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double r = y[k] - intercept - slope * x[k];
    ss_res += r * r;
  }
  return {intercept, slope, ss_total > 0 ? 1.0 - ss_res / ss_total : 1.0};
}

}  // namespace sph::scenarios
