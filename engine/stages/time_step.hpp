#pragma once
// Stage: the variable time step, the smallest of the limits of MODEL.md fact 5, with the limiting
// criterion recorded.
#include <array>
#include <span>
#include <string_view>

#include "engine/model.hpp"
#include "engine/particles.hpp"

namespace sph::engine {

enum class Criterion { Acoustic, Viscous, WallViscous, Force, Capillary, Fixed };
inline constexpr int criterion_count = 6;
constexpr std::string_view to_string(Criterion c) {
  constexpr std::array<std::string_view, criterion_count> names{
      "acoustic", "viscous", "wall-viscous", "force", "capillary", "fixed"};
  return names[static_cast<int>(c)];
}

struct Extremes {
  double speed2 = 0.0;         // max |v|² over fluid particles
  double acceleration2 = 0.0;  // max |a|² over fluid particles
};

// Max-reduction over a range (exact, so the result does not depend on the split).
template <int D>
Extremes fluid_extremes(IndexRange range, std::span<const Kind> kind, std::span<const Vec<D>> velocity,
                        std::span<const Vec<D>> acceleration);
inline Extremes join(const Extremes& a, const Extremes& b) {
  return {std::max(a.speed2, b.speed2), std::max(a.acceleration2, b.acceleration2)};
}

struct TimeStep {
  double dt;
  Criterion limit;
};

// Acoustic cfl·h/(c0+|v|max), viscous 0.125h²/ν, wall viscous 0.125h²/ν' (explicit drag only:
// the implicit drag is exact at any Δt), force 0.25√(h/|a|max), capillary 0.25√(ρ0h³/(2πσ)).
TimeStep choose_time_step(const Model& model, const Extremes& extremes);

}  // namespace sph::engine
