#pragma once
// Stage: fluid–fluid momentum exchange, pressure (eq. 2) and Morris viscosity with ν (eq. 3) or,
// where α > 0, Monaghan's artificial viscosity instead, on the pressure kernel, and optionally
// Monaghan's artificial stress. Writes the acceleration of fluid particles and, from the same
// pairs, each fluid particle's nearest fluid partner within the kernel's support (m, +∞ where
// none), which the shift's pair gate reads (stages/particle_shift.hpp); where δ-SPH is on, each
// fluid particle's density diffusion rate D_i over the same pairs (stages/density_diffusion.hpp);
// where the density rate is asked for (Verlet), eq. 1's sum over the fluid pairs,
// m_j F v_ij · x_ij, as DualSPHysics sums it in its force interaction: the continuity stage adds
// the pairs with a wall particle (stages/continuity.hpp). Wall particles are not written.
//
// Each pair is evaluated once, on the cluster list at the pressure kernel's radius
// (engine/cluster_loop.hpp's frames), and given to both particles. Per unit partner mass, with
// t_ij the pair's term for i: the sum form, Morris's term and the artificial viscosity and stress
// are odd (x_ji = −x_ij, v_ji = −v_ij), so i takes m_j t_ij and j takes −m_i t_ij; the tensile
// control's difference form and eq. 1's rate are even, so j takes +m_i t_ij. Per unit partner
// volume: δ-SPH's term is odd (ψ_ji = −ψ_ij), the concentration even. i's halves are summed over
// its partners lane by lane, j's over ci's members, and both are added in fixed point
// (engine/fixed_point_sum.hpp) with a bound on every term from the step's extremes, so the result
// does not depend on the thread count. Once every range has run, collect_fluid_forces writes the
// outputs.
#include <array>
#include <limits>
#include <span>

#include "density_diffusion.hpp"
#include "engine/cluster_list.hpp"
#include "engine/fixed_point_sum.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/thread_minimum.hpp"

namespace sph::engine {

struct ViscosityModel {
  double nu;          // m²/s (Morris)
  double eta2;        // m², η² = 0.01 h²
  double alpha = 0;   // artificial viscosity α; > 0 replaces the Morris term
  double c0 = 0, h = 0;
};

// Monaghan's (2000) artificial stress: to p_i/ρ_i² + p_j/ρ_j² it adds (R_i + R_j) f_ij⁴, with
// R = ε |p|/ρ² where p < 0 (0 elsewhere) and f_ij = W(r_ij)/W(Δp), Δp = dx: a short-range
// repulsion that holds particles apart where the liquid is in tension.
struct ArtificialStress {
  double epsilon = 0;        // ε, 0 = none
  double reference_W = 1;    // W(Δp)
};

// Sun et al.'s (2018) tensile instability control: where p_i < 0 and i is inside the liquid, the
// pressure force is −Σ_j m_j (p_j − p_i)/(ρ_i ρ_j) ∇_i W_ij instead of eq. 2's sum form, so a
// uniform tension pulls no pair together. Inside: the fluid's kernel concentration
// C_i = Σ_j V_j W_ij (self included) ≥ `interior`, or i has wall partners (the wall fills its
// kernel); elsewhere (a free surface) the sum form stays, which carries the surface's balance.
struct TensileControl {
  bool enabled = false;
  double interior = 0.95;
};

// A cluster's fields for the stage, one 8-lane row each, in ClusterList slot order (x and m come
// in its ClusterRecord): ρ, p/ρ², the density δ-SPH diffuses (ρ − ρ̄ with a memory, else ρ),
// V = m/ρ, p, min(p, 0)/ρ², v and ⟨∇ρ⟩. A row the stage's forms do not read is not packed.
template <int D>
struct ClusterFluidState {
  enum Row : std::size_t {
    Density, PressureOverDensity2, DiffusedDensity, Volume, Pressure, TensionOverDensity2, Velocity,
    Gradient = Velocity + D, Rows = Gradient + D
  };
  std::array<std::array<double, kernels::batch_lanes>, Rows> row;
};

// The extremes over the fluid particles that bound every term of the stage.
struct FluidExtremes {
  double heaviest = 0.0;                                             // kg
  double lightest_density = std::numeric_limits<double>::infinity();  // kg/m³
  double pressure_over_density2 = 0.0, tension_over_density2 = 0.0;   // largest |·|, m²/s²
  double pressure = 0.0;                                             // largest |p|, Pa
  double speed = 0.0;                                                // m/s
  double gradient = 0.0;                                             // largest |⟨∇ρ⟩|, kg/m⁴
  double diffused_lo = std::numeric_limits<double>::infinity(), diffused_hi = -diffused_lo;  // kg/m³
};
FluidExtremes join(const FluidExtremes& a, const FluidExtremes& b);

// Packs the rows of `clusters` and returns their extremes. Empty spans: `density_mean` (δ-SPH
// diffuses ρ), `pressure` (no tensile control), `tension_over_density2` (no artificial stress),
// `gradient` (Fourtakas's form or no δ-SPH): their rows are not packed.
template <int D>
FluidExtremes pack_cluster_fluid_state(IndexRange clusters, const ClusterList& list, std::span<const double> mass,
                                       std::span<const double> density, std::span<const double> pressure_over_density2,
                                       std::span<const double> density_mean, std::span<const double> pressure,
                                       std::span<const double> tension_over_density2, std::span<const Vec<D>> velocity,
                                       std::span<const Vec<D>> gradient, std::span<ClusterFluidState<D>> out);

// What the stage sums, per cluster slot: the acceleration with eq. 2's sum form, the one with the
// control's difference form (control only), eq. 1's rate (Verlet only), D_i / (2 δ h c0) (δ-SPH
// only), C_i without i's own term (control only), and the nearest partner.
template <int D>
struct FluidForceSums {
  FixedPointSum<D> acceleration, difference_form;
  FixedPointSum<1> density_rate, diffusion, concentration;
  ThreadMinimum nearest;
};

// Readies `sums` for the list's slots, with bounds from the extremes: each term's largest value
// (the kernel's max |dW/dr|, F r²/(r² + η²) ≤ max |dW/dr| / (2η)) times the most pairs a particle
// can be in.
template <int D, class Kernel>
void reset_fluid_force_sums(const ClusterList& list, const Kernel& W, const ViscosityModel& viscosity,
                            const ArtificialStress& stress, const TensileControl& control,
                            const DiffusionPart<D>& diffusion, bool density_rate, const FluidExtremes& extremes,
                            FluidForceSums<D>& sums);

template <int D, class Kernel>
void fluid_forces(IndexRange clusters, const ClusterList& list, const Kernel& W, const ViscosityModel& viscosity,
                  const ArtificialStress& stress, const TensileControl& control, const DiffusionPart<D>& diffusion,
                  bool density_rate, std::span<const ClusterRecord<D>> records,
                  std::span<const ClusterFluidState<D>> state, FluidForceSums<D>& sums);

// The outputs of the members of `clusters` from the sums: the acceleration (the control's form
// chosen per particle: it reads the wall partners of `neighbours`), the nearest partner, the
// density rate where `density_rate` is not empty, D_i into diffusion.rate where δ-SPH is on.
template <int D, class Kernel>
void collect_fluid_forces(IndexRange clusters, const ClusterList& list, const NeighbourList& neighbours,
                          const Kernel& W, const TensileControl& control, const DiffusionPart<D>& diffusion,
                          std::span<const ClusterFluidState<D>> state, const FluidForceSums<D>& sums,
                          std::span<Vec<D>> acceleration, std::span<double> nearest_fluid_partner,
                          std::span<double> density_rate);

}  // namespace sph::engine
