#pragma once
// Radial quadrature for the kernel tests: ∫ f(|x|) d^Dx = S_D ∫_0^s f(r) r^{D-1} dr with
// S_1 = 2, S_2 = 2π, S_3 = 4π, by 5-point Gauss–Legendre on sub-intervals whose ends fall on
// the kernels' break points (integer R), so each piece is a polynomial integrated exactly up to
// degree 9 and the result is accurate to round-off.
#include <array>
#include <cmath>
#include <numbers>

namespace sph::test {

template <int D, class F>
double radial_integral(F&& f, double h, double support_factor, int pieces_per_h = 8) {
  static constexpr std::array<double, 5> node{0.0, -0.5384693101056831, 0.5384693101056831,
                                              -0.9061798459386640, 0.9061798459386640};
  static constexpr std::array<double, 5> weight{0.5688888888888889, 0.4786286704993665,
                                                0.4786286704993665, 0.2369268850561891,
                                                0.2369268850561891};
  const double surface = D == 1 ? 2.0 : D == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi;
  const int pieces = static_cast<int>(std::lround(support_factor * pieces_per_h));
  const double width = support_factor * h / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double mid = (p + 0.5) * width;
    for (int q = 0; q < 5; ++q) {
      const double r = mid + 0.5 * width * node[q];
      sum += weight[q] * 0.5 * width * f(r) * std::pow(r, D - 1);
    }
  }
  return surface * sum;
}

}  // namespace sph::test
