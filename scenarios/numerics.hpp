#pragma once
// Scene object: the numerics of a run (resolution, kernel, integrator, step control, neighbour
// search, run length and output cadence), declared as parameters and applied to the model.
#include "engine/model.hpp"
#include "parameters.hpp"
#include "scene.hpp"

namespace sph::scenarios {

// The remedies for a liquid under tension a scene ships with (engine/model.hpp).
struct TensionRemedies {
  double delta_sph = 0.0;
  double delta_sph_memory = 0.0;  // h/c0
  double shifting = 0.0;
  double shifting_gate = 0.0;  // dx
};

struct NumericsDefaults {
  double dx;            // m
  double t_end;         // s
  double sample_every;  // s
  TensionRemedies remedies = {};
};

// Every scene of a drop with cohesion (docs/fast-impacts.md) ships two remedies. δ-SPH in the
// Antuono form takes the particle-scale noise of a fast impact to 5.5% of its kinetic energy (28%
// without) and lets the We 27.5 sheet spread to the experiment's 1.756 (1.577 without); it diffuses
// ρ − ρ̄, ρ̄ each particle's running mean over 10 h/c0, because the plain form leaves a 3D drop at
// rest no equilibrium (its Laplace jump rose 2.8 Pa/ms, σ_effective −16%; with the memory −7.8%).
// Shifting gated on pairs (A = 12, a fluid partner closer than 0.7 dx) opens the pairs the fast
// sheet still forms (34% of its fluid → 0.6%) and leaves a pair-free drop as it is (the same period
// to the last bit). The lattice (a kernel test: it must show the bare kernel's pairing) and the dam
// break (DualSPHysics' setup as validated) keep none.
inline constexpr TensionRemedies drop_remedies{.delta_sph = 0.1, .delta_sph_memory = 10.0, .shifting = 12.0, .shifting_gate = 0.7};

// h/dx = 2.0 in 2D and 3D. Measured (README, "Surface tension"): at h/dx = 1.3 a 2D drop jams
// into a soft solid (a mode-2 oscillation sticks at its largest deformation), and a 3D drop's
// period depends on its size while its static (Laplace) σ is 26% below the dynamic one; at
// h/dx = 2.0 a drop oscillates cleanly in both, and static and dynamic σ agree.
inline constexpr double default_h_over_dx = 2.0;

void declare_numerics(ParamSet& params, const NumericsDefaults& defaults);

struct Resolution {
  double dx, h, tension_h;  // m
  double h_over_dx, tension_h_factor;
  kernels::KernelKind kernel;
};
Resolution resolution(const ParamSet& params);

// Integrator, Courant number, neighbour search, fixed Δt, escape policy, cohesion form. Call after
// the fluid is applied (the Δt floor is a fraction of the acoustic step, which needs c0).
void apply_numerics(const ParamSet& params, const Resolution& res, engine::Model& model);

// The domain: a particle leaving [lo, hi] stops the run or is removed (the escape parameter).
template <int D>
void set_domain(engine::Model& model, const engine::Vec<D>& lo, const engine::Vec<D>& hi) {
  for (int d = 0; d < D; ++d) model.domain_lo[d] = lo[d], model.domain_hi[d] = hi[d];
}

template <int D>
void apply_run_control(const ParamSet& params, SceneSetup<D>& setup) {
  setup.t_end = params.real("t_end");
  setup.steps = static_cast<std::size_t>(params.integer("steps"));
  setup.sample_every = params.real("sample_every");
  setup.frame_every = params.real("frame_every");
  setup.nan_step = static_cast<std::size_t>(params.integer("fault_nan_step"));
}

}  // namespace sph::scenarios
