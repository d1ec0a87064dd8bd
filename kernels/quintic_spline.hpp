#pragma once
// The quintic spline of Morris (1996), support 3h, R = r/h:
//   W = α_d [(3 − R)_+^5 − 6 (2 − R)_+^5 + 15 (1 − R)_+^5],
// α_d: 1D 1/(120 h), 2D 7/(478π h²), 3D 1/(120π h³). A comparison kernel.
#include "kernel_math.hpp"

namespace sph::kernels {

template <int D>
struct QuinticSpline {
  static constexpr const char* name = "quintic-spline";
  static constexpr double support_factor = 3.0;

  static constexpr double unit_normalisation() {
    if constexpr (D == 1) return 1.0 / 120.0;
    else if constexpr (D == 2) return 7.0 / (478.0 * pi);
    else return 1.0 / (120.0 * pi);
  }

  double h, inv_h, alpha;
  explicit QuinticSpline(double smoothing_length)
      : h(smoothing_length), inv_h(1.0 / smoothing_length),
        alpha(unit_normalisation() / power_of_h<D>(smoothing_length)) {}

  double support() const { return support_factor * h; }
  // |dW/dr| is largest where d²W = 0: in R ∈ [0, 1], (3 − R)³ − 6 (2 − R)³ + 15 (1 − R)³ =
  // 6 − 18R² + 10R³ = 0, R = 0.75929848… (d²W > 0 on (1, 2), where (3 − R)³ > 6 (2 − R)³).
  double max_abs_dW() const { return -dW(0.7592984807384503 * h); }

  template <class T>
  T W(T r) const {
    const T R = r * inv_h;
    const T a = positive_part(3.0 - R), b = positive_part(2.0 - R), c = positive_part(1.0 - R);
    const T a2 = a * a, b2 = b * b, c2 = c * c;
    return alpha * (a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c);
  }
  template <class T>
  T dW(T r) const {
    const T R = r * inv_h;
    const T a = positive_part(3.0 - R), b = positive_part(2.0 - R), c = positive_part(1.0 - R);
    const T a2 = a * a, b2 = b * b, c2 = c * c;
    return -5.0 * alpha * inv_h * (a2 * a2 - 6.0 * b2 * b2 + 15.0 * c2 * c2);
  }
  template <class T>
  T d2W(T r) const {
    const T R = r * inv_h;
    const T a = positive_part(3.0 - R), b = positive_part(2.0 - R), c = positive_part(1.0 - R);
    return 20.0 * alpha * inv_h * inv_h * (a * a * a - 6.0 * b * b * b + 15.0 * c * c * c);
  }
};

}  // namespace sph::kernels
