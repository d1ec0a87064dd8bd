#pragma once
// The wetted diameter of an impact, φ = D_wet / d0, from the fluid particles below a height above
// the wall (the contact zone): twice the contact line's mean radius, the outermost particle's
// distance from the particles' lateral centre averaged over 16 azimuthal sectors (2D: the two
// sides), plus dx (a particle stands for a cell of width dx); φ_extent the same with the largest
// sector in place of the mean. Shared by the impact probe (scenarios/probes/impact_probe.hpp) and
// the wall-viscosity switch (scenarios/updaters/wall_viscosity_switch.hpp), so both see one φ. It
// allocates nothing: the switch evaluates it every step.
#include <cstddef>

#include "engine/particles.hpp"

namespace sph::scenarios {

template <int D>
struct ContactGeometry {
  double d0, dx;           // m
  double wall_surface;     // m, the wall's top in the last coordinate
  double contact_height;   // m above the surface: below it a particle touches the wall
  engine::Vec<D> axis;     // a point on the impact axis (its last coordinate unused)
};

struct ContactLine {
  double phi = 0.0, phi_extent = 0.0;
  std::size_t count = 0;       // fluid particles below the height
  double lowest_height = 1e30; // m above the surface, of the lowest of them
};

// φ of the fluid particles less than `below` above the wall surface (the contact zone:
// geometry.contact_height; +∞: every fluid particle, the spread a top view sees).
template <int D>
ContactLine contact_line(const engine::Particles<D>& particles, const ContactGeometry<D>& geometry, double below);

}  // namespace sph::scenarios
