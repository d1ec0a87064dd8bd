#pragma once
// The paper's modified quintic kernel (Wang & Niu 2017, eq. 7): support 2h, R = r/h,
//   W = α_d (1 − R/2)^4 (3R/4 + 1),  dW/dR = (5/64) α_d (R − 2)^3 (3R + 2),
//   d²W/dR² = (15/16) α_d R (R − 2)^2 ≥ 0.
// The second derivative never goes negative, so pairwise repulsion grows as particles approach
// (Swegle's criterion: no compressive pairing instability). Used for pressure, continuity and
// viscosity.
#include "kernel_math.hpp"

namespace sph::kernels {

template <int D>
struct QuinticMod {
  static constexpr const char* name = "quintic-mod";
  static constexpr double support_factor = 2.0;  // support radius / h

  // α_d · h^D. 1D: the paper prints 2/h, but only 1/h integrates to one (tests/kernels).
  static constexpr double unit_normalisation() {
    if constexpr (D == 1) return 1.0;
    else if constexpr (D == 2) return 21.0 / (8.0 * pi);
    else return 21.0 / (10.0 * pi);
  }

  double h, inv_h, alpha;
  explicit QuinticMod(double smoothing_length)
      : h(smoothing_length), inv_h(1.0 / smoothing_length),
        alpha(unit_normalisation() / power_of_h<D>(smoothing_length)) {}

  double support() const { return support_factor * h; }
  // |dW/dr| is largest at r = 0 (d²W ≥ 0): 5/4 α_d/h.
  double max_abs_dW() const { return -dW(0.0); }

  // t = (2 − R)_+ makes every expression vanish outside the support without a branch.
  template <class T>
  T W(T r) const {
    const T R = r * inv_h, t = positive_part(2.0 - R);
    const T t2 = t * t;
    return alpha * (1.0 / 64.0) * t2 * t2 * (3.0 * R + 4.0);
  }
  template <class T>
  T dW(T r) const {  // dW/dr
    const T R = r * inv_h, t = positive_part(2.0 - R);
    return -alpha * inv_h * (5.0 / 64.0) * t * t * t * (3.0 * R + 2.0);
  }
  template <class T>
  T d2W(T r) const {  // d²W/dr²
    const T R = r * inv_h, t = positive_part(2.0 - R);
    return alpha * inv_h * inv_h * (15.0 / 16.0) * R * t * t;
  }
};

}  // namespace sph::kernels
