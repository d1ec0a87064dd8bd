#pragma once
// Explicit instantiation of a stage for each dimension and pressure kernel, so the stage bodies
// stay in their own translation units.
#include "kernels/kernel_kind.hpp"

#define SPH_FOR_EACH_PRESSURE_KERNEL(MACRO)                                                      \
  MACRO(2, ::sph::kernels::QuinticMod<2>)                                                        \
  MACRO(3, ::sph::kernels::QuinticMod<3>)                                                        \
  MACRO(2, ::sph::kernels::CubicSpline<2>)                                                       \
  MACRO(3, ::sph::kernels::CubicSpline<3>)                                                       \
  MACRO(2, ::sph::kernels::WendlandC2<2>)                                                        \
  MACRO(3, ::sph::kernels::WendlandC2<3>)                                                        \
  MACRO(2, ::sph::kernels::QuinticSpline<2>)                                                     \
  MACRO(3, ::sph::kernels::QuinticSpline<3>)
