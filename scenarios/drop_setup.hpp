#pragma once
// The steps every drop scene shares: parameters for the drop, the resolved fluid and numerics
// applied to a model, and the drop's particles (laid out, with their relaxation declared for the
// runner to run).
#include "drop.hpp"
#include "fluid.hpp"
#include "numerics.hpp"
#include "relax.hpp"
#include "scene.hpp"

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

// The initial velocity field of a drop: its value at a particle's position.
template <int D>
using VelocityField = std::function<engine::Vec<D>(const engine::Vec<D>&)>;
template <int D>
VelocityField<D> uniform_velocity(const engine::Vec<D>& velocity) {
  return [velocity](const engine::Vec<D>&) { return velocity; };
}

// Appends the drop's particles at `centre` to the setup's, given `velocity`, and declares their
// relaxation (at rest, for the scene's relax_time, in a domain of ±4 radii around the drop), after
// which they are given `velocity` again.
template <int D>
void add_drop_particles(SceneSetup<D>& setup, const DropScene& scene, const engine::Vec<D>& centre,
                        const VelocityField<D>& velocity);

}  // namespace sph::scenarios
