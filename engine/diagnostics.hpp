#pragma once
// Whole-system measurements: energies, momentum, centre of mass and the state checksum. Sums go
// through reduce_blocks, so they are the same whatever the thread count.
#include <cstdint>

#include "simulation.hpp"

namespace sph::engine {

struct Energy {
  double kinetic = 0.0;   // Σ ½ m v²
  double internal = 0.0;  // Σ m e(ρ) over the fluid, Tait: de/dρ = p/ρ² (J); with tension
                          // clipped, the compression part alone (de/dρ = max(p, 0)/ρ²)
  double wall_internal = 0.0;  // the same over the wall's particles: compression the wall stores
  double cohesion = 0.0;  // pair potential −k Σ_i Σ_{j≠i} m_i m_j W̃_ij, whose gradient is the cohesion force
  double gravity = 0.0;   // Σ m g z
  double total() const { return kinetic + internal + wall_internal + cohesion + gravity; }
};

template <int D>
Energy energy(const Simulation<D>& sim);

template <int D>
Vec<D> fluid_momentum(const Particles<D>& p);
template <int D>
Vec<D> fluid_centre_of_mass(const Particles<D>& p);
template <int D>
double fluid_mass(const Particles<D>& p);

// Kinetic energy of the particle-scale velocity noise, Σ_i ½ m_i |v_i − ṽ_i|² over the fluid (J),
// by two references ṽ_i, from one loop over the pairs: weights m_j W(r_ij) on a cubic B-spline of
// the pressure kernel's support, over i and its fluid neighbours. Motion that SPH cannot resolve
// (particles jostling about their neighbours) is counted; it is part of the kinetic energy, not
// dissipated, and it spreads nothing.
//  - about_mean: ṽ_i the weighted mean velocity. A linear flow has none in the bulk, but within
//    2h of a free surface the mean misses v_i by ∇v times the neighbourhood's centroid offset (up
//    to h): a resolved gradient, which the mean counts as noise in a thin sheet.
//  - beyond_linear: ṽ_i the value at x_i of the weighted least-squares linear fit a + B (x − x_i):
//    every linear flow has none. The fit's 1 + D parameters absorb some noise too (about
//    (1 + D)/N_eff of white noise over N_eff weighted neighbours, more in a sheet a few particles
//    thick). Where the neighbours do not span D dimensions (a line of particles, an isolated
//    pair) the fit is undetermined and the mean is used.
struct VelocityNoise {
  double about_mean = 0.0, beyond_linear = 0.0;
};
template <int D>
VelocityNoise velocity_noise(const Simulation<D>& sim);

// The fraction of fluid particles with a fluid neighbour closer than dx/2 (clumped: one close
// pair is a collision, many are the pairing instability), and the fraction whose Tait pressure
// is negative (in tension).
template <int D>
double clumped_fraction(const Simulation<D>& sim);
template <int D>
double tension_fraction(const Simulation<D>& sim);

// The pairs within `support` in segment `segment` of every fluid particle's list, and the
// smallest squared distance between two fluid particles (+∞ if none): the counts the summaries
// and benchmarks report.
template <int D>
double fluid_pairs_within(const Simulation<D>& sim, Segment segment, double support);
// The ordered pairs of fluid particles within the cohesion kernel's support (on the cluster list:
// the neighbour list holds the wide segment only where a stage needs it); 0 without cohesion.
template <int D>
double cohesion_pairs(const Simulation<D>& sim);
template <int D>
double nearest_fluid_pair2(const Simulation<D>& sim);

// FNV-1a over position, velocity and density of every particle, in id order: equal states give
// equal checksums whatever the sort order or thread count.
template <int D>
std::uint64_t checksum(const Particles<D>& p);

}  // namespace sph::engine
