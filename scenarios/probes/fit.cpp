#include "fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph::scenarios {

double DampedCosine::value(double t) const {
  return offset + std::exp(-damping * t) * (decaying_offset + amplitude * std::cos(omega * t + phase));
}

namespace {
struct LinearPart {
  double c, d, A, B, sse;
};

Eigen::Vector4d basis(double t, double omega, double beta) {
  const double e = std::exp(-beta * t);
  return {1.0, e, e * std::cos(omega * t), e * std::sin(omega * t)};
}

LinearPart solve_linear(const std::vector<double>& t, const std::vector<double>& y, double omega, double beta) {
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Eigen::Vector4d b = basis(t[k], omega, beta);
    normal += b * b.transpose();
    rhs += b * y[k];
  }
  const Eigen::Vector4d x = normal.ldlt().solve(rhs);
  double sse = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double r = y[k] - basis(t[k], omega, beta).dot(x);
    sse += r * r;
  }
  return {x[0], x[1], x[2], x[3], sse};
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
      // Denser near 0, never 0 itself: there the decaying and constant offsets coincide.
      const double beta = 0.5 * omega * (j + 0.1) * (j + 0.1) / (beta_steps * beta_steps);
      const double sse = solve_linear(t, y, omega, beta).sse;
      if (sse < best) best = sse, best_omega = omega, best_beta = beta;
    }
  }
  double step_omega = 0.02 * best_omega, step_beta = 0.02 * best_omega;
  for (int iteration = 0; iteration < 200 && step_omega > 1e-9 * best_omega; ++iteration) {
    bool improved = false;
    for (const auto& [dw, db] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
      const double omega = best_omega + dw * step_omega;
      const double beta = std::max(1e-4 * best_omega, best_beta + db * step_beta);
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
  fit.decaying_offset = lin.d;
  fit.amplitude = std::hypot(lin.A, lin.B);
  fit.phase = std::atan2(-lin.B, lin.A);  // A cos + B sin = a cos(ωt + φ)
  fit.damping = best_beta;
  fit.omega = best_omega;
  fit.rms_residual = std::sqrt(lin.sse / y.size());
  fit.r_squared = total > 0 ? 1.0 - lin.sse / total : 0.0;
  return fit;
}

Polynomial fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, int degree) {
  if (x.size() != y.size() || x.size() < static_cast<std::size_t>(degree) + 1)
    throw std::invalid_argument("fit_polynomial: too few points");
  Eigen::MatrixXd A(x.size(), degree + 1);
  const Eigen::Map<const Eigen::VectorXd> b(y.data(), static_cast<Eigen::Index>(y.size()));
  for (std::size_t k = 0; k < x.size(); ++k)
    for (int p = 0; p <= degree; ++p) A(k, p) = std::pow(x[k], p);
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  const double total = (b.array() - b.mean()).square().sum(), residual = (A * c - b).squaredNorm();
  return {std::vector<double>(c.data(), c.data() + c.size()), total > 0 ? 1.0 - residual / total : 1.0};
}

Line fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const Polynomial p = fit_polynomial(x, y, 1);
  return {p.c[0], p.c[1], p.r_squared};
}

}  // namespace sph::scenarios
