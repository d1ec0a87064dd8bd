#pragma once
// Scene object: a flat wall, normal +e_{D−1}, of fixed particles on a lattice of spacing dx in
// `layers` layers below its surface (dynamic boundary condition: they carry density and
// pressure but never move). The surface is half a spacing above the top layer, where a fluid
// lattice resting on it would end. It covers a square (3D) or segment (2D) of half-width
// `half_width` about `centre`: only the area the drop can reach.
#include "engine/model.hpp"
#include "engine/particles.hpp"
#include "parameters.hpp"

namespace sph::scenarios {

template <int D>
struct Wall {
  double surface;                  // height of the wall surface (m)
  engine::Vec<D> centre;           // lateral centre (its last coordinate is ignored)
  double half_width;               // m
  int layers = 3;
};

// The parameters every wall scene reads: gravity, nu_wall, wall_drag, wall_layers, adhesion.
void declare_wall(ParamSet& params);
// Switches the wall on in the model (after the fluid is applied): its friction ν' (nu_wall, which
// must be resolved), drag integration, gravity, and the adhesion force.
void apply_wall(const ParamSet& params, engine::Model& model);

// The wall_layers parameter: "auto" is as many layers as the kernel support is deep (a fluid
// particle at the surface then sees a full kernel of wall); an explicit value must reach as deep.
int wall_layers(ParamSet& params, double support, double dx);

template <int D>
std::size_t add_wall(engine::Particles<D>& particles, const Wall<D>& wall, double dx, double rho0);

// Height of the top layer of wall particles.
template <int D>
double top_layer(const Wall<D>& wall, double dx) { return wall.surface - 0.5 * dx; }

}  // namespace sph::scenarios
