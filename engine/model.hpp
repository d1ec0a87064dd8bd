#pragma once
// What the engine integrates: the physics of MODEL.md and the numerics chosen for it, as plain
// values. Scenes (scenarios/) fill it in from user parameters; the engine never reads strings.
#include <limits>

#include "kernels/kernel_kind.hpp"
#include "neighbour_search.hpp"
#include "vec.hpp"

namespace sph::engine {

enum class Integrator { Verlet, KickDriftKick };
enum class WallDrag { Implicit, Explicit };
// Cohesion through p̃/ρ̃² with ρ̃ summed (general), or through the exact cancellation
// p̃/ρ̃² = −k (MODEL.md fact 1), which needs no ρ̃.
enum class CohesionForm { Cancelled, General };
enum class EscapePolicy { Stop, Remove };
// Where the Tait equation's tension (p < 0) acts between fluid particles: through the pressure
// kernel as eq. 6 has it; nowhere (p⁺ = max(p, 0), the internal energy clipped to match); or
// through the cohesion's cubic B-spline W̃, whose W̃'' < 0 inside r < 1.2 h keeps close pairs
// apart under tension (the paper's reason for giving tension its own kernel). Without cohesion
// there is no W̃ loop and TensionKernel clips. Difference: where p_i < 0 and i is away from a
// free surface, i's pressure force takes the difference form −Σ m_j (p_j − p_i)/(ρ_i ρ_j) ∇W,
// which a uniform tension leaves at zero (Sun et al. 2018's tensile instability control, δ+-SPH).
// docs/fast-impacts.md measures them.
enum class TaitTension { PressureKernel, Clipped, TensionKernel, Difference };
enum class WallBoundary { Dynamic, Extrapolated };
enum class DiffusionForm { Antuono, Fourtakas };

struct Model {
  // Resolution (m).
  double dx = 0.0;
  double h = 0.0;  // smoothing length of the pressure kernel
  kernels::KernelKind pressure_kernel = kernels::KernelKind::QuinticMod;

  // Fluid: Tait equation of state (eq. 4) and Morris viscosity (eq. 3).
  double rho0 = 1000.0;  // kg/m³
  double c0 = 20.0;      // m/s
  double gamma = 7.0;
  double nu = 1e-6;      // m²/s
  double eta2_factor = 0.01;  // η² = 0.01 h² (MODEL.md fact 4)
  double artificial_viscosity = 0.0;  // Monaghan's α; > 0 replaces the Morris term (dam break)
  TaitTension tait_tension = TaitTension::PressureKernel;
  // δ-SPH density diffusion between fluid particles (Molteni & Colagrossi 2009): δ, 0 = none, with
  // the linear part of the density field left alone (Antuono et al. 2010, renormalised
  // gradients) or only its hydrostatic part (Fourtakas et al. 2019); stages/density_diffusion.hpp.
  double density_diffusion = 0.0;
  DiffusionForm diffusion_form = DiffusionForm::Antuono;
  // What δ-SPH diffuses: ρ itself (0), or ρ − ρ̄, ρ̄ its running mean over this many h/c0
  // (Antuono form only). A liquid at rest (ρ = ρ̄) is then left alone, whatever its density
  // profile; fluctuations faster than the mean are diffused as before.
  double diffusion_memory = 0.0;
  // Monaghan's (2000) artificial stress where p < 0: ε, 0 = none (exponent n = 4, reference
  // spacing dx).
  double artificial_stress = 0.0;
  // Particle shifting with the free-surface treatment (stages/particle_shift.hpp): A, 0 = none.
  double shifting = 0.0;
  // Shift only particles whose nearest fluid partner is closer than this many dx (0 = every
  // particle): the shift then opens pairs and leaves a liquid without pairs as it is.
  double shifting_gate = 0.0;

  // Cohesion (eq. 5, 6): p̃ = −k ρ̃² on a cubic B-spline of smoothing length h̃.
  bool cohesion = false;
  double cohesion_k = 0.0;        // m⁵/(kg·s²)
  double tension_h = 0.0;         // h̃ = tension_h_factor · h
  double sigma_for_time_step = 0.0;  // N/m, for the capillary limit only
  CohesionForm cohesion_form = CohesionForm::Cancelled;
  bool tension_diagnostics = false;  // compute ρ̃ even when the force does not need it

  // Wall (dynamic boundary condition) with its own viscosity ν' (MODEL.md fact 5).
  bool wall = false;
  double wall_viscosity = 0.0;    // m²/s; scenes may change it between steps
  WallDrag wall_drag = WallDrag::Implicit;
  bool tangential_wall_friction = false;  // ν' drags the velocity along the wall only
  // Monaghan's α against the wall particles alone (fluid pairs keep their own viscosity): damps
  // the particle-scale approach of fluid to wall. The dam break sets it with its fluid α.
  double wall_artificial_viscosity = 0.0;
  // The wall's pressure: its own continuity density (dynamic boundary condition), or extrapolated
  // from the fluid (Adami, Hu & Adams 2012).
  WallBoundary wall_boundary = WallBoundary::Dynamic;

  // Optional fluid–wall attraction (the paper's Fig. 6): a = 2 k_a Σ_wall m_j ∇W_a(r; h).
  bool adhesion = false;
  double adhesion_k = 0.0;        // m⁵/(kg·s²)

  double gravity = 0.0;           // m/s², along −e_{D−1}

  // Uniform velocity damping v ← v e^{−ζΔt} (1/s), for relaxing a drop before a run; 0 = none.
  double damping_rate = 0.0;

  // Time integration and step control (MODEL.md fact 5 and "Time integration").
  Integrator integrator = Integrator::KickDriftKick;
  int verlet_corrector_every = 40;
  double cfl = 0.2;               // acoustic: Δt ≤ cfl · h / (c0 + |v|max)
  double viscous_factor = 0.125;  // Δt ≤ 0.125 h² / ν
  double force_factor = 0.25;     // Δt ≤ 0.25 √(h / |a|max)
  double capillary_factor = 0.25; // Δt ≤ 0.25 √(ρ h³ / (2π σ))
  double fixed_dt = 0.0;          // > 0: use this Δt instead of the limits
  double dt_floor = 0.0;          // a Δt below this stops the run (s)

  // Neighbour search: lists built with radius (support + skin), rebuilt when any particle has
  // moved more than skin/2 since the last build.
  SearchKind search = SearchKind::CellList;
  double skin = 0.0;              // m

  // The domain: a particle leaving it stops the run or is removed, as the scene chooses.
  double domain_lo[3] = {0, 0, 0}, domain_hi[3] = {0, 0, 0};
  EscapePolicy escape = EscapePolicy::Stop;

  double eta2() const { return eta2_factor * h * h; }
  double tait_b() const { return c0 * c0 * rho0 / gamma; }
  double narrow_support() const;  // pressure kernel support
  double wide_support() const { return cohesion ? 2.0 * tension_h : 0.0; }
  bool needs_tension_density() const {
    return cohesion && (cohesion_form == CohesionForm::General || tension_diagnostics);
  }
  // The default cohesion: each pair once, on the fluid particles' cluster list. The general form
  // and the Tait tension routed through W̃ gather per-particle stresses through the neighbour
  // list's wide segment instead.
  bool cohesion_on_clusters() const {
    return cohesion && cohesion_form != CohesionForm::General && !tension_routed();
  }
  // The Tait tension routed through the cohesion's kernel W̃ (it needs cohesion's pairs).
  bool tension_routed() const { return cohesion && tait_tension == TaitTension::TensionKernel; }
  // The neighbour list holds the wide (cohesion) segment only where a stage or ρ̃ reads it: it is
  // four fifths of a 3D list's entries and most of its rebuild.
  bool needs_wide_list() const { return cohesion && (!cohesion_on_clusters() || tension_diagnostics); }
};

inline double Model::narrow_support() const {
  return kernels::with_kernel<3>(pressure_kernel, h, [](auto k) { return k.support(); });
}

}  // namespace sph::engine
