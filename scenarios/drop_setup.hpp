#pragma once
// The steps every drop scene shares: parameters for the drop, the resolved fluid and numerics
// applied to a model, and the drop's particles (laid out, then relaxed at rest).
#include "drop.hpp"
#include "fluid.hpp"
#include "numerics.hpp"
#include "relax.hpp"

namespace sph::scenarios {

void declare_drop(ParamSet& params, double d0_default, double relax_default);

struct DropScene {
  Resolution res;
  Fluid fluid;
  engine::Model model;  // fluid + numerics applied; the scene adds wall, gravity, adhesion, domain
  double radius;        // m
  Layout layout;
  double relax_time;    // s
};

// Resolves the fluid for a drop of the given radius moving at up to `speed` (c0, k), with the
// extra pressure (hydrostatic, ...) the scene expects.
DropScene resolve_drop_scene(ParamSet& params, int dim, double speed, double extra_pressure = 0.0);

// The drop's particles at `centre`, relaxed at rest, then given `velocity`.
template <int D>
engine::Particles<D> drop_particles(const DropScene& scene, const engine::Vec<D>& centre,
                                    const engine::Vec<D>& velocity);

}  // namespace sph::scenarios
