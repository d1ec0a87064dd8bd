#pragma once
// The pressure kernel is chosen at run time (`--set kernel=...`) but every inner loop is compiled
// for one kernel type: `with_kernel` turns the runtime choice into a template argument once.
#include <array>
#include <optional>
#include <string_view>

#include "cubic_spline.hpp"
#include "quintic_mod.hpp"
#include "quintic_spline.hpp"
#include "wendland_c2.hpp"

namespace sph::kernels {

enum class KernelKind { QuinticMod, Cubic, WendlandC2, QuinticSpline };

inline constexpr std::array<std::pair<KernelKind, std::string_view>, 4> kernel_names{{
    {KernelKind::QuinticMod, "quintic-mod"},
    {KernelKind::Cubic, "cubic"},
    {KernelKind::WendlandC2, "wendland-c2"},
    {KernelKind::QuinticSpline, "quintic-spline"},
}};

constexpr std::string_view to_string(KernelKind kind) {
  for (const auto& [k, name] : kernel_names)
    if (k == kind) return name;
  return "?";
}

constexpr std::optional<KernelKind> parse_kernel(std::string_view name) {
  for (const auto& [k, n] : kernel_names)
    if (n == name) return k;
  return std::nullopt;
}

// Calls f(Kernel{h}) with the kernel type that `kind` names.
template <int D, class F>
decltype(auto) with_kernel(KernelKind kind, double h, F&& f) {
  switch (kind) {
    case KernelKind::Cubic: return f(CubicSpline<D>(h));
    case KernelKind::WendlandC2: return f(WendlandC2<D>(h));
    case KernelKind::QuinticSpline: return f(QuinticSpline<D>(h));
    case KernelKind::QuinticMod: break;
  }
  return f(QuinticMod<D>(h));
}

}  // namespace sph::kernels
