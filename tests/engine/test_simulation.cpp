// The SPH step as a whole (engine/simulation.cpp): conservation, the cohesion's two forms,
// graph pruning and determinism across thread counts.
#include <doctest/doctest.h>
#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <random>

#include "engine/diagnostics.hpp"
#include "support/scenes.hpp"

using namespace sph;
using engine::Vec;

namespace {
// A drop with a random velocity field, so pressure, viscosity and cohesion all act.
template <int D>
engine::Simulation<D> stirred_drop(const test::Overrides& overrides = {}) {
  auto setup = test::build_scene<D>("still-drop", overrides);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> u(0.0, 0.05);
  for (auto& v : setup.particles.velocity)
    for (int d = 0; d < D; ++d) v[d] = u(rng);
  setup.particles.velocity_previous = setup.particles.velocity;
  return engine::Simulation<D>(std::move(setup.particles), setup.model);
}
}  // namespace

TEST_CASE_TEMPLATE("linear momentum is conserved to round-off (pressure, cohesion, viscosity)", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  for (const char* integrator : {"kdk", "verlet"}) {
    CAPTURE(integrator);
    // Verlet with δ-SPH is stable at cfl 0.1 only (docs/stability.md): at 0.2 this drop blows up
    // (speeds of 265 m/s by step 200) while still conserving momentum.
    const bool verlet = std::string(integrator) == "verlet";
    auto sim = stirred_drop<D>({{"integrator", integrator}, {"nu", "1e-4"}, {"cfl", verlet ? "0.1" : "0.2"}});
    const Vec<D> p0 = engine::fluid_momentum(sim.particles());
    double scale = 0.0;  // Σ m |v|: the size of the momenta that must cancel
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      scale += sim.particles().mass[i] * sim.particles().velocity[i].norm();
    std::vector<Vec<D>> v0(sim.particles().size());  // by particle id: sorting may reorder them
    for (std::size_t i = 0; i < v0.size(); ++i) v0[sim.particles().id[i]] = sim.particles().velocity[i];
    for (int s = 0; s < 300; ++s) sim.step();
    const Vec<D> p1 = engine::fluid_momentum(sim.particles());
    // Each pair force is antisymmetric bit for bit (x_ji = −x_ij exactly, the rest symmetric), so
    // only the summation order rounds: ~1e-16 per step, 300 steps, a few hundred terms.
    CHECK((p1 - p0).norm() < 1e-11 * scale);
    // The forces that cancel did act: the particles' momenta changed by far more than their sum.
    double changed = 0.0;
    const auto& p = sim.particles();
    double fastest = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      changed += p.mass[i] * (p.velocity[i] - v0[p.id[i]]).norm();
      fastest = std::max(fastest, p.velocity[i].norm());
    }
    CHECK(changed > 1e-3 * scale);
    // And the drop stayed a liquid: stirred at 0.05 m/s a component, no particle runs away.
    CHECK(fastest < 1.0);
  }
}

TEST_CASE_TEMPLATE("cohesion through rho~ equals the cancelled form 2k sum m grad W~", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  auto cancelled = stirred_drop<D>();
  auto general = stirred_drop<D>({{"cohesion_form", "general"}});
  cancelled.step();
  general.step();
  const auto& a = cancelled.derivatives().cohesion_acceleration;
  const auto& b = general.derivatives().cohesion_acceleration;
  // By particle id: the general form's list keeps the wide segment, so its search sorts the
  // particles on cells of another size.
  std::vector<std::size_t> in_general(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) in_general[general.particles().id[i]] = i;
  double largest = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec<D>& same = b[in_general[cancelled.particles().id[i]]];
    largest = std::max(largest, a[i].norm()), worst = std::max(worst, (a[i] - same).norm());
  }
  CHECK(largest > 0.0);
  // (−k ρ̃²)/ρ̃² rounds to −k within an ulp or two, so the forms agree to ~1e-15 relative.
  CHECK(worst < 1e-13 * largest);
  const auto names = general.graph().node_names();
  CHECK(std::count(names.begin(), names.end(), "tension_density") == 1);
  const auto edges = general.graph().edges();
  CHECK(std::count(edges.begin(), edges.end(), std::pair<std::string, std::string>{"tension_density", "cohesion"}) == 1);
}

namespace {
std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}
template <int D>
std::vector<std::string> graph_of(const std::string& scene, const test::Overrides& overrides) {
  auto setup = test::build_scene<D>(scene, overrides);
  return sorted(engine::Simulation<D>(engine::Particles<D>{}, setup.model).graph().node_names());
}
}  // namespace

TEST_CASE("graph pruning: each scene's graph holds exactly the stages it needs") {
  // Kick-drift-kick drifts the density in `density_update` (no separate continuity rate).
  // (`position_mass` packs x and m for the density drift, `cluster_records` those of each
  // cluster for the once-per-pair fluid forces and cohesion, `cluster_fluid_state` the clusters'
  // other fields for the fluid forces, `pair_state` x, m, ρ and p/ρ² for the density gradient
  // and the wall forces.)
  const std::vector<std::string> kdk_core{"accelerations", "cluster_fluid_state", "cluster_records", "density_update",
                                          "equation_of_state", "fluid_forces", "kdk_close", "kdk_open", "neighbours",
                                          "pair_state", "position_mass", "time_step"};
  auto with = [](std::vector<std::string> v, std::initializer_list<const char*> extra) {
    for (auto e : extra) v.push_back(e);
    return sorted(v);
  };
  // Every drop scene diffuses density (δ-SPH, Antuono form: the renormalised gradient first, the
  // diffusion rate inside fluid_forces, of ρ minus its running mean) and shifts the particles of
  // pairs (the gated shift).
  auto unshifted = [&](std::initializer_list<const char*> extra) {
    auto v = with(kdk_core, extra);
    for (auto e : {"apply_density_diffusion", "density_gradient", "density_mean"}) v.push_back(e);
    return sorted(v);
  };
  auto drop = [&](std::initializer_list<const char*> extra) {
    auto v = unshifted(extra);
    for (auto e : {"apply_shift", "particle_shift"}) v.push_back(e);
    return sorted(v);
  };
  // A drop in free space: cohesion, no wall, no gravity, no adhesion, no ρ̃.
  CHECK(graph_of<2>("still-drop", {}) == drop({"cohesion"}));
  // Without surface tension there is no cohesion stage either; without δ-SPH no diffusion.
  CHECK(graph_of<3>("still-drop", {{"sigma", "0"}}) == drop({}));
  CHECK(graph_of<2>("still-drop", {{"delta_sph", "0"}, {"shifting", "0"}}) == with(kdk_core, {"cohesion"}));
  // ρ̃ is summed only when asked for (diagnostics) or needed (general form).
  CHECK(graph_of<2>("still-drop", {{"tension_diagnostics", "true"}}) ==
        drop({"cohesion", "tension_density"}));
  // On a wall under gravity: wall and gravity stages; adhesion only when switched on.
  CHECK(graph_of<2>("drop-on-wall", {}) == drop({"cohesion", "gravity", "wall_forces"}));
  CHECK(graph_of<3>("drop-on-wall", {{"adhesion", "0.5"}}) ==
        drop({"adhesion", "cohesion", "gravity", "wall_forces"}));
  CHECK(graph_of<2>("drop-on-wall", {{"gravity", "0"}}) ==
        drop({"cohesion", "wall_forces"}));
  // Velocity damping only where asked for (laplace's damping_rate, for a static equilibrium).
  const test::Overrides laplace{{"dx", "0.08e-3"}};
  CHECK(graph_of<2>("laplace", laplace) == drop({"cohesion", "damping", "tension_density"}));
  auto undamped = laplace;
  undamped.emplace_back("damping_rate", "0");
  CHECK(graph_of<2>("laplace", undamped) == drop({"cohesion", "tension_density"}));
  // The tension remedies and wall options add their stages only when switched on.
  // δ-SPH's Fourtakas form needs no gradient; nor, without a memory, a running mean.
  CHECK(graph_of<2>("drop-on-wall", {{"delta_sph_form", "fourtakas"}, {"delta_sph_memory", "0"}, {"shifting", "0"}}) ==
        with(kdk_core, {"apply_density_diffusion", "cohesion", "gravity", "wall_forces"}));
  CHECK(graph_of<2>("drop-on-wall", {{"shifting", "0"}}) == unshifted({"cohesion", "gravity", "wall_forces"}));
  CHECK(graph_of<2>("drop-on-wall", {{"wall_boundary", "extrapolated"}}) ==
        drop({"cohesion", "gravity", "wall_forces", "wall_pressure"}));
  CHECK(graph_of<2>("drop-on-wall", {{"tait_tension", "clip"}, {"artificial_stress", "0.2"},
                                     {"wall_friction", "tangential"}}) ==
        drop({"cohesion", "gravity", "wall_forces"}));
  // The Verlet graph has one update stage and no density drift stage; its continuity stage reads
  // the packed records `pair_state` and `pair_motion` (v).
  CHECK(graph_of<2>("still-drop", {{"integrator", "verlet"}, {"delta_sph", "0"}, {"shifting", "0"}}) ==
        sorted({"accelerations", "cluster_fluid_state", "cluster_records", "cohesion", "continuity", "equation_of_state", "fluid_forces", "neighbours",
                "pair_motion", "pair_state", "time_step", "verlet_update"}));
  // Verlet without cohesion: the fluid forces' clusters all the same.
  CHECK(graph_of<2>("still-drop", {{"integrator", "verlet"}, {"delta_sph", "0"}, {"shifting", "0"}, {"sigma", "0"}}) ==
        sorted({"accelerations", "cluster_fluid_state", "cluster_records", "continuity", "equation_of_state", "fluid_forces", "neighbours", "pair_motion",
                "pair_state", "time_step", "verlet_update"}));
  // Verlet integrates the diffusion as part of the density rate; the running mean and the shift
  // close its step too.
  CHECK(graph_of<2>("still-drop", {{"integrator", "verlet"}}) ==
        sorted({"accelerations", "add_density_diffusion", "apply_shift", "cluster_fluid_state", "cluster_records", "cohesion", "continuity",
                "density_gradient", "density_mean", "equation_of_state", "fluid_forces", "neighbours",
                "pair_motion", "pair_state", "particle_shift", "time_step", "verlet_update"}));
}

TEST_CASE_TEMPLATE("1 and 2 threads give bitwise-identical states", V, Vec<2>, Vec<3>) {
  constexpr int D = V::RowsAtCompileTime;
  auto run = [](int threads, const char* integrator) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    auto setup = test::relaxed_scene<D>("drop-on-wall", {{"integrator", integrator}, {"adhesion", "0.3"},
                                                        {"tension_diagnostics", "true"}});
    engine::Simulation<D> sim(std::move(setup.particles), setup.model);
    for (int s = 0; s < 150; ++s) sim.step();
    return engine::checksum(sim.particles());
  };
  for (const char* integrator : {"kdk", "verlet"}) {
    CAPTURE(integrator);
    CHECK(run(1, integrator) == run(2, integrator));
  }
}
