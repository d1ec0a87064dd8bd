#pragma once
// Stage: uniform velocity damping, dv/dt = −ζ v, for relaxing a drop before a run. It adds ζ to
// the implicit drag rate λ (or sets λ = ζ where no wall stage wrote it this step), so the
// integrators' exact drag update applies it: v ← v e^{−ζΔt}.
#include <span>

#include "engine/particles.hpp"

namespace sph::engine {

inline void uniform_damping(IndexRange range, double rate, bool add_to_wall_drag,
                            std::span<const Kind> kind, std::span<double> drag_rate) {
  for (std::size_t i = range.begin; i < range.end; ++i)
    drag_rate[i] = kind[i] == Kind::Fluid ? (add_to_wall_drag ? drag_rate[i] : 0.0) + rate : 0.0;
}

}  // namespace sph::engine
