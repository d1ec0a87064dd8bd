#pragma once
// Rayleigh's small-amplitude oscillation of a free drop (mode n), and the σ a measured frequency
// implies: 2D ω² = n(n²−1) σ/(ρR³), 3D ω² = n(n−1)(n+2) σ/(ρR³).
#include <cmath>
#include <numbers>

namespace sph::scenarios {

inline double rayleigh_factor(int dim, int n) {
  return dim == 2 ? n * (n * n - 1.0) : n * (n - 1.0) * (n + 2.0);
}
inline double rayleigh_omega(int dim, int n, double sigma, double rho, double radius) {
  return std::sqrt(rayleigh_factor(dim, n) * sigma / (rho * radius * radius * radius));
}
inline double rayleigh_period(int dim, int n, double sigma, double rho, double radius) {
  return 2.0 * std::numbers::pi / rayleigh_omega(dim, n, sigma, rho, radius);
}
inline double sigma_from_omega(int dim, int n, double omega, double rho, double radius) {
  return omega * omega * rho * radius * radius * radius / rayleigh_factor(dim, n);
}

}  // namespace sph::scenarios
