#pragma once
// The cubic B-spline (Monaghan & Lattanzio 1985), support 2h, R = r/h:
//   W = α_d (2/3 − R² + R³/2) for R < 1,  α_d (2 − R)³/6 for 1 ≤ R < 2,
// written as α_d [(2 − R)_+³ − 4 (1 − R)_+³] / 6, which is the same polynomial without a branch.
// The cohesion kernel (with h̃ = 1.8 h), and a pressure kernel for comparison: its second
// derivative is negative near the origin, the root of the pairing instability.
#include "kernel_math.hpp"

namespace sph::kernels {

template <int D>
struct CubicSpline {
  static constexpr const char* name = "cubic";
  static constexpr double support_factor = 2.0;

  static constexpr double unit_normalisation() {
    if constexpr (D == 1) return 1.0;
    else if constexpr (D == 2) return 15.0 / (7.0 * pi);
    else return 3.0 / (2.0 * pi);
  }

  double h, inv_h, alpha;
  explicit CubicSpline(double smoothing_length)
      : h(smoothing_length), inv_h(1.0 / smoothing_length),
        alpha(unit_normalisation() / power_of_h<D>(smoothing_length)) {}

  double support() const { return support_factor * h; }

  template <class T>
  T W(T r) const {
    const T R = r * inv_h, a = positive_part(2.0 - R), b = positive_part(1.0 - R);
    return alpha * (1.0 / 6.0) * (a * a * a - 4.0 * b * b * b);
  }
  template <class T>
  T dW(T r) const {
    const T R = r * inv_h, a = positive_part(2.0 - R), b = positive_part(1.0 - R);
    return -alpha * inv_h * 0.5 * (a * a - 4.0 * b * b);
  }
  // max |dW/dr|: |dW/dR| = α (2R − 3R²/2) on R < 1 peaks at R = 2/3 with 2α/3 (and is α/2 at R = 1).
  double max_abs_dW() const { return alpha * inv_h * (2.0 / 3.0); }
  template <class T>
  T d2W(T r) const {
    const T R = r * inv_h, a = positive_part(2.0 - R), b = positive_part(1.0 - R);
    return alpha * inv_h * inv_h * (a - 4.0 * b);
  }
};

}  // namespace sph::kernels
