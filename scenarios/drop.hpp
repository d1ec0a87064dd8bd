#pragma once
// Scene object: a drop. Its particles are laid out in rings (2D) or shells (3D) of spacing
// ≈ dx, so the surface starts smooth, or cut from a square/cubic lattice. Each particle's mass is
// ρ0 times the volume it stands for (its ring's or shell's share), so the drop starts at ρ0.
#include <cstdint>

#include "engine/particles.hpp"

namespace sph::scenarios {

enum class Layout { Shells, Lattice };

template <int D>
struct Drop {
  double radius;  // m
  engine::Vec<D> centre;
  engine::Vec<D> velocity;
  Layout layout = Layout::Shells;
};

// Appends the drop's fluid particles; returns how many.
template <int D>
std::size_t add_drop(engine::Particles<D>& particles, const Drop<D>& drop, double dx, double rho0);

}  // namespace sph::scenarios
