#pragma once
// Wendland C2 (Wendland 1995; Dehnen & Aly 2012), support 2h, R = r/h:
//   W = α_d (1 − R/2)^4 (2R + 1).
// α_d: 2D 7/(4π h²), 3D 21/(16π h³); in 1D the same polynomial integrates to one with 3/(4h).
// A comparison kernel: its second derivative is negative near the origin, like the cubic's.
#include "kernel_math.hpp"

namespace sph::kernels {

template <int D>
struct WendlandC2 {
  static constexpr const char* name = "wendland-c2";
  static constexpr double support_factor = 2.0;

  static constexpr double unit_normalisation() {
    if constexpr (D == 1) return 3.0 / 4.0;
    else if constexpr (D == 2) return 7.0 / (4.0 * pi);
    else return 21.0 / (16.0 * pi);
  }

  double h, inv_h, alpha;
  explicit WendlandC2(double smoothing_length)
      : h(smoothing_length), inv_h(1.0 / smoothing_length),
        alpha(unit_normalisation() / power_of_h<D>(smoothing_length)) {}

  double support() const { return support_factor * h; }
  // |dW/dr| is largest where d²W = 0, R = 1/2: 135/128 α_d/h.
  double max_abs_dW() const { return -dW(0.5 * h); }

  // With t = (2 − R)_+: W = α t^4 (2R + 1)/16.
  template <class T>
  T W(T r) const {
    const T R = r * inv_h, t = positive_part(2.0 - R);
    const T t2 = t * t;
    return alpha * (1.0 / 16.0) * t2 * t2 * (2.0 * R + 1.0);
  }
  template <class T>
  T dW(T r) const {
    const T R = r * inv_h, t = positive_part(2.0 - R);
    return -alpha * inv_h * (5.0 / 8.0) * R * t * t * t;
  }
  template <class T>
  T d2W(T r) const {
    const T R = r * inv_h, t = positive_part(2.0 - R);
    return alpha * inv_h * inv_h * (5.0 / 8.0) * t * t * (4.0 * R - 2.0);
  }
};

}  // namespace sph::kernels
