#pragma once
// Small helpers shared by the kernels: π and the per-dimension normalisation pattern.
#include <numbers>

#include "simd.hpp"

namespace sph::kernels {

inline constexpr double pi = std::numbers::pi;

// h^D, the length scale the normalisation α_d divides by.
template <int D>
constexpr double power_of_h(double h) {
  static_assert(D >= 1 && D <= 3, "kernels are defined for 1, 2 and 3 dimensions");
  if constexpr (D == 1) return h;
  else if constexpr (D == 2) return h * h;
  else return h * h * h;
}

// max(x, 0): a truncated power basis without a branch (compiles to maxsd; the batch form is in
// simd.hpp).
constexpr double positive_part(double x) { return x > 0.0 ? x : 0.0; }

}  // namespace sph::kernels
