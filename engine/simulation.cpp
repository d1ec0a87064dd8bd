#include "simulation.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "parallel.hpp"
#include "stages/adhesion.hpp"
#include "stages/cohesion.hpp"
#include "stages/continuity.hpp"
#include "stages/density_diffusion.hpp"
#include "stages/density_gradient.hpp"
#include "stages/damping.hpp"
#include "stages/equation_of_state.hpp"
#include "stages/fluid_forces.hpp"
#include "stages/gravity.hpp"
#include "stages/guards.hpp"
#include "stages/integrate.hpp"
#include "stages/particle_shift.hpp"
#include "stages/tension_density.hpp"
#include "stages/wall_forces.hpp"
#include "stages/wall_pressure.hpp"

namespace sph::engine {

template <int D>
void Derivatives<D>::resize(std::size_t n) {
  density_rate.assign(n, 0.0);
  drag_rate.assign(n, 0.0);
  pressure_over_density2.assign(n, 0.0);
  tension_over_density2.assign(n, 0.0);
  diffusion_rate.assign(n, 0.0);
  nearest_fluid_partner.assign(n, 0.0);
  for (auto* v : {&density_gradient, &drag_normal, &shift, &fluid_acceleration, &wall_acceleration, &cohesion_acceleration,
                  &adhesion_acceleration, &acceleration})
    v->assign(n, Vec<D>::Zero());
}

template <int D>
Simulation<D>::Simulation(Particles<D> particles, const Model& model)
    : particles_(std::move(particles)), model_(model),
      rebuild_({model.narrow_support(), model.needs_wide_list() ? model.wide_support() : 0.0, model.skin, model.search}) {
  derivatives_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.kind[i] == Kind::Fluid) {
      cluster_edge_ = std::pow(8.0 * particles_.mass[i] / model_.rho0, 1.0 / D);
      break;
    }
  rebuild_.update(particles_, list_, true);  // probes may read the list before the first step
  build_clusters();
  force_rebuild_ = false;
  pair_kernel_valid_ = false;
  build_graph();
}

template <int D>
Simulation<D>::~Simulation() = default;

template <int D>
void Simulation<D>::build_clusters() {
  const double pressure_radius = model_.narrow_support() + model_.skin;
  if (!model_.cohesion) {
    build_cluster_list<D>(particles_.position, particles_.kind, cluster_edge_, pressure_radius, pressure_clusters_,
                          cluster_workspace_);
    return;
  }
  const std::array<double, 2> radii{model_.wide_support() + model_.skin, pressure_radius};
  const std::array<ClusterList*, 2> lists{&clusters_, &pressure_clusters_};
  build_cluster_lists<D>(particles_.position, particles_.kind, cluster_edge_, radii, lists, cluster_workspace_);
}

template <int D>
void Simulation<D>::step() {
  if (nan_step_ != 0 && steps_ + 1 == nan_step_ && particles_.size() > 0)
    for (std::size_t i = 0; i < particles_.size(); ++i)
      if (particles_.id[i] == 0) particles_.velocity[i][0] = std::numeric_limits<double>::quiet_NaN();
  graph_.run();
  ++steps_;
}

template <int D>
void Simulation<D>::save(io::BinaryWriter& out) const {
  particles_.for_each_field([&](const auto& field) { out.put(field); });
  const_cast<Derivatives<D>&>(derivatives_).for_each_array([&](const auto& array) { out.put(array); });
  out.put(list_.rows), out.put(list_.index);
  for (const ClusterList* c : {&clusters_, &pressure_clusters_})
    out.put(c->member), out.put(c->count), out.put(c->row), out.put(c->partner), out.put(c->most_pairs);
  rebuild_.save(out);
  out.put(pair_kernel_), out.put(pair_kernel_valid_);
  out.put(model_.wall_viscosity), out.put(time_), out.put(steps_), out.put(last_step_), out.put(limit_counts_);
  out.put(removed_), out.put(force_rebuild_);
}

template <int D>
void Simulation<D>::load(io::BinaryReader& in) {
  const std::size_t n = particles_.size();
  particles_.for_each_field([&](auto& field) { in.get(field); });
  derivatives_.for_each_array([&](auto& array) { in.get(array); });
  if (particles_.size() != n || derivatives_.acceleration.size() != n)
    throw std::runtime_error("checkpoint holds another number of particles than the scene");
  in.get(list_.rows), in.get(list_.index);
  for (ClusterList* c : {&clusters_, &pressure_clusters_})
    in.get(c->member), in.get(c->count), in.get(c->row), in.get(c->partner), in.get(c->most_pairs);
  rebuild_.load(in);
  in.get(pair_kernel_), in.get(pair_kernel_valid_);
  in.get(model_.wall_viscosity), in.get(time_), in.get(steps_), in.get(last_step_), in.get(limit_counts_);
  in.get(removed_), in.get(force_rebuild_);
}

template <int D>
std::string Simulation<D>::describe(std::size_t i) const {
  const char* kinds[] = {"fluid", "wall", "removed"};
  std::string where;
  for (int d = 0; d < D; ++d) where += fmt::format("{}{:.6g}", d ? ", " : "", particles_.position[i][d]);
  return fmt::format("particle {} ({}) at ({}) m", particles_.id[i],
                     kinds[static_cast<int>(particles_.kind[i])], where);
}

template <int D>
void Simulation<D>::check_finite(const char* stage, const char* field, std::span<const double> values,
                                 int width) const {
  const std::size_t n = values.size() / static_cast<std::size_t>(width);
  const std::size_t bad = reduce_blocks(
      n, no_particle, [&](IndexRange r) { return first_non_finite(r, values, width); },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
  if (bad != no_particle)
    throw NumericalFailure(fmt::format("non-finite {} after stage {} at step {} (t = {:.6g} s): {}",
                                       field, stage, steps_ + 1, time_, describe(bad)));
}

template <int D>
void Simulation<D>::check_domain(const char* stage) {
  auto outside = [&](IndexRange r) {
    return first_outside<D>(r, particles_.kind, particles_.position, model_.domain_lo, model_.domain_hi);
  };
  auto first = [](std::size_t a, std::size_t b) { return std::min(a, b); };
  std::size_t bad = reduce_blocks(particles_.size(), no_particle, outside, first);
  if (bad == no_particle) return;
  if (model_.escape == EscapePolicy::Stop)
    throw NumericalFailure(fmt::format("a particle left the domain in stage {} at step {} (t = {:.6g} s): {}",
                                       stage, steps_ + 1, time_, describe(bad)));
  for (; bad != no_particle; bad = outside({bad + 1, particles_.size()})) {
    particles_.kind[bad] = Kind::Removed;
    particles_.velocity[bad].setZero();
    particles_.velocity_previous[bad].setZero();
    ++removed_;
  }
  force_rebuild_ = true;
}

// The fields the stages declare (TaskGraph::Access). Besides the particle and derivative arrays
// of the same names: "list" (the neighbour list), "pair_kernel" (the density drift's per-entry
// cache and its validity), "rebuild_request" (a forced rebuild after a removal), "time" and
// "step" (the chosen Δt and its criterion).
namespace {
using Fields = std::vector<std::string>;
const Fields particle_fields{"id",       "kind",     "mass",     "position",        "velocity",
                             "velocity_previous",   "density",  "density_previous", "pressure",
                             "tension_density", "density_mean"};
// What a domain check may change: it removes escaped particles and asks for a rebuild.
const Fields domain_check{"kind", "velocity", "velocity_previous", "rebuild_request"};
Fields operator+(Fields a, const Fields& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

template <int D>
void Simulation<D>::build_graph() {
  const std::size_t n = particles_.size();
  const Tait eos(model_.rho0, model_.c0, model_.gamma);
  const double wall_floor = model_.rho0;
  const bool kdk = model_.integrator == Integrator::KickDriftKick;
  auto doubles = [](auto& v) { return as_doubles<D>(std::span<const Vec<D>>(v)); };
  const bool tangential = model_.wall && model_.tangential_wall_friction;
  auto drag_normal = [this, tangential] {
    return tangential ? std::span<Vec<D>>(derivatives_.drag_normal) : std::span<Vec<D>>();
  };

  kernels::with_kernel<D>(model_.pressure_kernel, model_.h, [&](auto W) {
    const kernels::CubicSpline<D> W_tension(model_.tension_h > 0 ? model_.tension_h : model_.h);
    const kernels::CubicSpline<D> W_adhesion(model_.h);

    if (kdk) {
      graph_.add("kdk_open", [=, this] {
        const double dt = last_step_.dt;
        for_blocks(n, [&](IndexRange r) {
          kdk_open<D>(r, dt, particles_.kind, derivatives_.acceleration, derivatives_.drag_rate, drag_normal(),
                      particles_.position, particles_.velocity);
        });
        time_ += dt;
        check_finite("kdk_open", "position", doubles(particles_.position), D);
        check_domain("kdk_open");
      }, {.reads = {"step", "time", "kind", "acceleration", "drag_rate", "drag_normal", "position", "velocity"},
          .writes = Fields{"position", "velocity", "time"} + domain_check});
    }
    // A rebuild sorts the particles, so it rewrites every particle field.
    graph_.add("neighbours", [=, this] {
      if (rebuild_.update(particles_, list_, force_rebuild_)) {
        build_clusters();
        force_rebuild_ = false;
        pair_kernel_valid_ = false;
      }
    }, {.reads = {"position", "rebuild_request"},
        .writes = particle_fields + Fields{"list", "clusters", "pair_kernel", "rebuild_request"}});

    // x and m packed, one 32-byte record a particle, for the density drift, whose batches then
    // load each lane's x_j and m_j at once (engine/pair_loop.hpp).
    const bool routed_tension = model_.tension_routed();
    if (kdk) {
      position_mass_.resize(n);
      graph_.add("position_mass", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          pack_position_mass<D>(r, particles_.position, particles_.mass, position_mass_);
        });
      }, {.reads = {"position", "mass"}, .writes = {"position_mass"}});
    }
    // x and m of each cluster as batches, for the once-per-pair fluid forces and cohesion
    // (engine/cluster_loop.hpp; the two lists hold the same clusters).
    graph_.add("cluster_records", [=, this] {
      cluster_records_.resize(pressure_clusters_.clusters());
      for_blocks(pressure_clusters_.clusters(), block_clusters, [&](IndexRange r) {
        pack_cluster_records<D>(r, pressure_clusters_, particles_.position, particles_.mass, cluster_records_);
      });
    }, {.reads = {"position", "mass", "clusters"}, .writes = {"cluster_records"}});

    // Kick-drift-kick drifts the density with the positions; Verlet integrates the density rate
    // (below, once the velocities are packed).
    if (kdk) {
      const double list_radius = model_.narrow_support() + model_.skin;
      graph_.add("density_update", [=, this] {
        const double dt = last_step_.dt;
        pair_kernel_.resize(list_.entries());
        for_blocks(n, [&](IndexRange r) {
          continuity_along_drift<D>(r, list_, W, list_radius, dt, wall_floor, pair_kernel_valid_, particles_.kind,
                                    position_mass_, particles_.velocity, pair_kernel_, particles_.density);
        });
        pair_kernel_valid_ = true;
        check_finite("density_update", "density", particles_.density, 1);
      }, {.reads = {"step", "list", "kind", "position_mass", "velocity"}, .writes = {"density", "pair_kernel"}});
    }

    // Tait tension kept out of the pressure kernel (clipped, or routed through W̃), and the
    // tension field the tension kernel or the artificial stress reads.
    const bool split_tension =
        model_.tait_tension == TaitTension::Clipped || model_.tait_tension == TaitTension::TensionKernel;
    const bool tension_field = routed_tension || model_.artificial_stress > 0.0;
    auto tension_over_density2 = [this, tension_field] {
      return tension_field ? std::span<double>(derivatives_.tension_over_density2) : std::span<double>();
    };
    graph_.add("equation_of_state", [=, this] {
      for_blocks(n, [&](IndexRange r) {
        equation_of_state(r, eos, split_tension, particles_.density, particles_.pressure,
                          derivatives_.pressure_over_density2, tension_over_density2());
      });
      check_finite("equation_of_state", "pressure", particles_.pressure, 1);
    }, {.reads = {"density"}, .writes = {"pressure", "pressure_over_density2", "tension_over_density2"}});
    if (model_.wall && model_.wall_boundary == WallBoundary::Extrapolated) {  // the wall's state from the fluid's
      graph_.add("wall_pressure", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          wall_pressure<D>(r, list_, W, eos, model_.gravity, particles_.kind, particles_.position, particles_.density,
                           particles_.pressure, derivatives_.pressure_over_density2);
        });
        check_finite("wall_pressure", "pressure", particles_.pressure, 1);
      }, {.reads = {"list", "kind", "position", "density", "pressure"},
          .writes = {"density", "pressure", "pressure_over_density2"}});
    }

    // x, m, ρ, p/ρ² and the density δ-SPH diffuses packed, one 64-byte record a particle, for the
    // loops of the density gradient and the fluid forces (engine/pair_loop.hpp).
    const bool diffusion_memory = model_.density_diffusion > 0.0 && model_.diffusion_memory > 0.0;
    auto density_mean = [=, this] {
      return diffusion_memory ? std::span<const double>(particles_.density_mean) : std::span<const double>();
    };
    pair_state_.resize(n);
    graph_.add("pair_state", [=, this] {
      for_blocks(n, [&](IndexRange r) {
        pack_pair_state<D>(r, particles_.position, particles_.mass, particles_.density,
                           derivatives_.pressure_over_density2, density_mean(), pair_state_);
      });
    }, {.reads = {"position", "mass", "density", "pressure_over_density2", "density_mean"}, .writes = {"pair_state"}});

    // δ-SPH: the renormalised density gradient (Antuono's form) here; the diffusion rate itself is
    // summed in the fluid-force stage's loop over the same pairs (stages/density_diffusion.hpp).
    const bool diffusion_on = model_.density_diffusion > 0.0;
    const bool renormalised = diffusion_on && model_.diffusion_form == DiffusionForm::Antuono;
    if (renormalised) {
      graph_.add("density_gradient", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          density_gradient<D>(r, list_, W, particles_.kind, pair_state_, derivatives_.density_gradient);
        });
        check_finite("density_gradient", "density gradient", doubles(derivatives_.density_gradient), D);
      }, {.reads = {"list", "kind", "pair_state"}, .writes = {"density_gradient"}});
    }
    auto diffusion = [=, this] {
      if (!diffusion_on) return DiffusionPart<D>{};
      return DiffusionPart<D>{{model_.density_diffusion, model_.h, model_.c0, model_.rho0, model_.gravity, model_.eta2()},
                              renormalised, derivatives_.diffusion_rate};
    };
    // v packed, one record a particle, for Verlet's continuity over the wall pairs (engine/pair_loop.hpp).
    if (!kdk) {
      pair_motion_.resize(n);
      graph_.add("pair_motion", [=, this] {
        for_blocks(n, [&](IndexRange r) { pack_pair_motion<D>(r, particles_.velocity, pair_motion_); });
      }, {.reads = {"velocity"}, .writes = {"pair_motion"}});
    }

    if (model_.needs_tension_density()) {
      graph_.add("tension_density", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          tension_density<D>(r, list_, W_tension, particles_.kind, particles_.position, particles_.mass, particles_.tension_density);
        });
        check_finite("tension_density", "tension density", particles_.tension_density, 1);
      }, {.reads = {"list", "kind", "position", "mass"}, .writes = {"tension_density"}});
    }

    const ViscosityModel viscosity{model_.nu, model_.eta2(), model_.artificial_viscosity, model_.c0, model_.h};
    const ArtificialStress stress{model_.artificial_stress, W.W(model_.dx)};
    const TensileControl control{model_.tait_tension == TaitTension::Difference};
    const bool stress_on = model_.artificial_stress > 0.0;
    // Each fluid cluster's fields as rows, for the once-per-pair fluid forces, and their extremes.
    graph_.add("cluster_fluid_state", [=, this] {
      const auto none = std::span<const double>();
      const std::size_t clusters = pressure_clusters_.clusters();
      cluster_fluid_state_.resize(clusters);
      fluid_extremes_ = reduce_blocks(clusters, FluidExtremes{}, [&](IndexRange r) {
        return pack_cluster_fluid_state<D>(
            r, pressure_clusters_, particles_.mass, particles_.density, derivatives_.pressure_over_density2,
            density_mean(), control.enabled ? std::span<const double>(particles_.pressure) : none,
            stress_on ? std::span<const double>(derivatives_.tension_over_density2) : none, particles_.velocity,
            renormalised ? std::span<const Vec<D>>(derivatives_.density_gradient) : std::span<const Vec<D>>(),
            cluster_fluid_state_);
      }, [](const FluidExtremes& a, const FluidExtremes& b) { return join(a, b); });
    }, {.reads = {"clusters", "mass", "density", "pressure_over_density2", "density_mean", "pressure",
                  "tension_over_density2", "velocity", "density_gradient"},
        .writes = {"cluster_fluid_state"}});
    auto fluid_density_rate = [=, this] { return kdk ? std::span<double>() : std::span<double>(derivatives_.density_rate); };
    graph_.add("fluid_forces", [=, this] {
      const DiffusionPart<D> diffusion_part = diffusion();
      const std::size_t clusters = pressure_clusters_.clusters();
      reset_fluid_force_sums<D>(pressure_clusters_, W, viscosity, stress, control, diffusion_part, !kdk, fluid_extremes_,
                                fluid_force_sums_);
      for_blocks(clusters, block_clusters, [&](IndexRange r) {
        fluid_forces<D>(r, pressure_clusters_, W, viscosity, stress, control, diffusion_part, !kdk, cluster_records_,
                        cluster_fluid_state_, fluid_force_sums_);
      });
      // Wall particles get zero (and no partner); the fluid's values come from the sums.
      for_blocks(n, [&](IndexRange r) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
          if (particles_.kind[i] == Kind::Fluid) continue;
          derivatives_.fluid_acceleration[i].setZero();
          derivatives_.nearest_fluid_partner[i] = std::numeric_limits<double>::infinity();
          if (!kdk) derivatives_.density_rate[i] = 0.0;
          if (diffusion_on) derivatives_.diffusion_rate[i] = 0.0;
        }
      });
      for_blocks(clusters, block_clusters, [&](IndexRange r) {
        collect_fluid_forces<D>(r, pressure_clusters_, list_, W, control, diffusion_part, cluster_fluid_state_,
                                fluid_force_sums_, derivatives_.fluid_acceleration, derivatives_.nearest_fluid_partner,
                                fluid_density_rate());
      });
      check_finite("fluid_forces", "acceleration", doubles(derivatives_.fluid_acceleration), D);
      if (diffusion_on) check_finite("fluid_forces", "density diffusion rate", derivatives_.diffusion_rate, 1);
    }, {.reads = {"clusters", "list", "kind", "cluster_records", "cluster_fluid_state"},
        .writes = Fields{"fluid_acceleration", "nearest_fluid_partner", "diffusion_rate"} + (kdk ? Fields{} : Fields{"density_rate"})});
    if (!kdk) {  // Verlet's density rate: the fluid pairs' sum above, the pairs with a wall particle here
      graph_.add("continuity", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          add_wall_continuity<D>(r, list_, W, particles_.kind, pair_state_, pair_motion_, derivatives_.density_rate);
        });
        check_finite("continuity", "density rate", derivatives_.density_rate, 1);
      }, {.reads = {"list", "kind", "pair_state", "pair_motion", "density_rate"}, .writes = {"density_rate"}});
    }
    if (diffusion_on && !kdk) {  // Verlet integrates the rate: add the diffusion to it
      graph_.add("add_density_diffusion", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          apply_density_diffusion(r, 1.0, particles_.kind, derivatives_.diffusion_rate, derivatives_.density_rate);
        });
      }, {.reads = {"kind", "diffusion_rate", "density_rate"}, .writes = {"density_rate"}});
    }
    std::vector<std::span<const Vec<D>>> contributions{derivatives_.fluid_acceleration};
    Fields contribution_fields{"fluid_acceleration"};

    if (model_.gravity != 0.0) {
      graph_.add("gravity", [=, this] {
        for_blocks(n, [&](IndexRange r) { gravity<D>(r, model_.gravity, particles_.kind, derivatives_.fluid_acceleration); });
      }, {.reads = {"kind", "fluid_acceleration"}, .writes = {"fluid_acceleration"}});
    }
    if (model_.wall) {
      graph_.add("wall_forces", [=, this] {
        const WallFriction friction{model_.wall_viscosity, model_.eta2(), model_.wall_drag,
                                    model_.wall_artificial_viscosity, model_.c0, model_.h, tangential};
        for_blocks(n, [&](IndexRange r) {
          wall_forces<D>(r, list_, W, friction, particles_.kind, pair_state_, particles_.velocity,
                         derivatives_.wall_acceleration, derivatives_.drag_rate, drag_normal());
        });
        check_finite("wall_forces", "acceleration", doubles(derivatives_.wall_acceleration), D);
        check_finite("wall_forces", "drag rate", derivatives_.drag_rate, 1);
      }, {.reads = {"list", "kind", "pair_state", "velocity"}, .writes = {"wall_acceleration", "drag_rate", "drag_normal"}});
      contributions.push_back(derivatives_.wall_acceleration);
      contribution_fields.push_back("wall_acceleration");
    }
    if (model_.damping_rate > 0.0) {
      const bool add = model_.wall;
      graph_.add("damping", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          uniform_damping(r, model_.damping_rate, add, particles_.kind, derivatives_.drag_rate);
        });
      }, {.reads = {"kind", "drag_rate"}, .writes = {"drag_rate"}});
    }
    if (model_.cohesion) {
      const double k = model_.cohesion_k;
      auto routed = [this, routed_tension] {
        return routed_tension ? std::span<const double>(derivatives_.tension_over_density2) : std::span<const double>();
      };
      Fields reads{"list", "kind", "position", "mass"};
      if (routed_tension) reads.push_back("tension_over_density2");
      if (model_.cohesion_form == CohesionForm::General) {
        reads.push_back("tension_density");
        graph_.add("cohesion", [=, this] {
          for_blocks(n, [&](IndexRange r) {
            cohesion_from_tension_density<D>(r, list_, W_tension, k, particles_.kind, particles_.position, particles_.mass,
                                             particles_.tension_density, routed(), derivatives_.cohesion_acceleration);
          });
          check_finite("cohesion", "acceleration", doubles(derivatives_.cohesion_acceleration), D);
        }, {.reads = reads, .writes = {"cohesion_acceleration"}});
      } else if (routed_tension) {
        graph_.add("cohesion", [=, this] {
          for_blocks(n, [&](IndexRange r) {
            cohesion<D>(r, list_, W_tension, k, particles_.kind, particles_.position, particles_.mass, routed(),
                        derivatives_.cohesion_acceleration);
          });
          check_finite("cohesion", "acceleration", doubles(derivatives_.cohesion_acceleration), D);
        }, {.reads = reads, .writes = {"cohesion_acceleration"}});
      } else {  // each pair once, on the cluster list (stages/cohesion.hpp)
        graph_.add("cohesion", [=, this] {
          const std::size_t clusters = clusters_.clusters();
          cohesion_sums_.reset(clusters_.member.size(),
                               cohesion_sum_bound<D>(clusters_, W_tension, k, particles_.kind, particles_.mass));
          for_blocks(clusters, block_clusters, [&](IndexRange r) {
            cohesion_once_per_pair<D>(r, clusters_, W_tension, k, cluster_records_, cohesion_sums_);
          });
          std::fill(derivatives_.cohesion_acceleration.begin(), derivatives_.cohesion_acceleration.end(), Vec<D>::Zero());
          for_blocks(clusters, block_clusters, [&](IndexRange r) {
            collect_cohesion<D>(r, clusters_, cohesion_sums_, derivatives_.cohesion_acceleration);
          });
          check_finite("cohesion", "acceleration", doubles(derivatives_.cohesion_acceleration), D);
        }, {.reads = Fields{"clusters", "cluster_records", "kind", "mass"}, .writes = {"cohesion_acceleration"}});
      }
      contributions.push_back(derivatives_.cohesion_acceleration);
      contribution_fields.push_back("cohesion_acceleration");
    }
    if (model_.adhesion) {
      graph_.add("adhesion", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          adhesion<D>(r, list_, W_adhesion, model_.adhesion_k, particles_.kind, particles_.position, particles_.mass, derivatives_.adhesion_acceleration);
        });
        check_finite("adhesion", "acceleration", doubles(derivatives_.adhesion_acceleration), D);
      }, {.reads = {"list", "kind", "position", "mass"}, .writes = {"adhesion_acceleration"}});
      contributions.push_back(derivatives_.adhesion_acceleration);
      contribution_fields.push_back("adhesion_acceleration");
    }

    graph_.add("accelerations", [=, this] {
      for_blocks(n, [&](IndexRange r) { sum_accelerations<D>(r, contributions, derivatives_.acceleration); });
    }, {.reads = contribution_fields, .writes = {"acceleration"}});

    auto time_step = [=, this] {
      const Extremes e = reduce_blocks(
          n, Extremes{},
          [&](IndexRange r) { return fluid_extremes<D>(r, particles_.kind, particles_.velocity, derivatives_.acceleration); },
          [](const Extremes& a, const Extremes& b) { return join(a, b); });
      last_step_ = choose_time_step(model_, e);
      ++limit_counts_[static_cast<int>(last_step_.limit)];
      if (last_step_.dt < model_.dt_floor)
        throw NumericalFailure(fmt::format(
            "the time step collapsed at step {} (t = {:.6g} s): dt = {:.3e} s is below the floor "
            "{:.3e} s, limited by the {} criterion",
            steps_ + 1, time_, last_step_.dt, model_.dt_floor, to_string(last_step_.limit)));
    };
    const Access time_step_access{.reads = {"time", "kind", "velocity", "acceleration"}, .writes = {"step"}};

    // Particle shifting closes either integrator's step, positions and velocities at the new time level.
    auto add_particle_shift = [&] {
      if (model_.shifting <= 0.0) return;
      const ParticleShift shifting{model_.shifting, W.W(model_.dx), 0.1 * model_.dx, model_.shifting_gate * model_.dx};
      graph_.add("particle_shift", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          particle_shift<D>(r, list_, W, shifting, last_step_.dt, particles_.kind, particles_.position,
                            particles_.velocity, particles_.mass, particles_.density,
                            derivatives_.nearest_fluid_partner, derivatives_.shift);
        });
      }, {.reads = {"list", "step", "kind", "position", "velocity", "mass", "density", "nearest_fluid_partner"},
          .writes = {"shift"}});
      graph_.add("apply_shift", [=, this] {
        for_blocks(n, [&](IndexRange r) { apply_shift<D>(r, particles_.kind, derivatives_.shift, particles_.position); });
        check_finite("apply_shift", "position", doubles(particles_.position), D);
        check_domain("apply_shift");
      }, {.reads = {"kind", "shift", "position"}, .writes = Fields{"position"} + domain_check});
    };
    if (kdk && model_.density_diffusion > 0.0) {  // after the step's last density reader, with the step's Δt
      graph_.add("apply_density_diffusion", [=, this] {
        const double dt = last_step_.dt;
        for_blocks(n, [&](IndexRange r) {
          apply_density_diffusion(r, dt, particles_.kind, derivatives_.diffusion_rate, particles_.density);
        });
        check_finite("apply_density_diffusion", "density", particles_.density, 1);
      }, {.reads = {"step", "kind", "diffusion_rate", "density"}, .writes = {"density"}});
    }
    // ρ̄ after the step's last density write (Model::diffusion_memory).
    auto add_density_mean = [=, this] {
      if (!diffusion_memory) return;
      const double memory_time = model_.diffusion_memory * model_.h / model_.c0;
      graph_.add("density_mean", [=, this] {
        const double dt = last_step_.dt;
        for_blocks(n, [&](IndexRange r) {
          update_density_mean(r, dt, memory_time, particles_.density, particles_.density_mean);
        });
      }, {.reads = {"step", "density", "density_mean"}, .writes = {"density_mean"}});
    };
    if (kdk) {
      add_density_mean();
      graph_.add("kdk_close", [=, this] {
        for_blocks(n, [&](IndexRange r) {
          kdk_close<D>(r, last_step_.dt, particles_.kind, derivatives_.acceleration, derivatives_.drag_rate,
                       drag_normal(), particles_.velocity);
        });
        check_finite("kdk_close", "velocity", doubles(particles_.velocity), D);
      }, {.reads = {"step", "kind", "acceleration", "drag_rate", "drag_normal", "velocity"}, .writes = {"velocity"}});
      add_particle_shift();  // with the step's own Δt, before the next one is chosen
      graph_.add("time_step", time_step, time_step_access);
    } else {
      graph_.add("time_step", time_step, time_step_access);
      graph_.add("verlet_update", [=, this] {
        const bool corrector = (steps_ + 1) % static_cast<std::size_t>(model_.verlet_corrector_every) == 0;
        const double dt = last_step_.dt;
        for_blocks(n, [&](IndexRange r) {
          verlet_update<D>(r, dt, corrector, wall_floor, particles_.kind, derivatives_.acceleration, derivatives_.density_rate,
                           derivatives_.drag_rate, drag_normal(), particles_.position, particles_.velocity, particles_.velocity_previous, particles_.density,
                           particles_.density_previous);
        });
        time_ += dt;
        check_finite("verlet_update", "velocity", doubles(particles_.velocity), D);
        check_finite("verlet_update", "density", particles_.density, 1);
        check_domain("verlet_update");
      }, {.reads = {"step", "time", "kind", "acceleration", "density_rate", "drag_rate", "drag_normal", "position",
                    "velocity", "velocity_previous", "density", "density_previous"},
          .writes = Fields{"position", "velocity", "velocity_previous", "density", "density_previous", "time"} +
                    domain_check});
      add_density_mean();
      add_particle_shift();
    }
  });
}

template <int D>
std::map<std::string, std::vector<std::span<const std::byte>>> Simulation<D>::declared_fields() const {
  auto bytes = [](const auto& v) { return std::as_bytes(std::span(v)); };
  auto one = [](const auto& x) { return std::as_bytes(std::span(&x, 1)); };
  const auto& p = particles_;
  const auto& d = derivatives_;
  return {{"id", {bytes(p.id)}},
          {"kind", {bytes(p.kind)}},
          {"mass", {bytes(p.mass)}},
          {"position", {bytes(p.position)}},
          {"velocity", {bytes(p.velocity)}},
          {"velocity_previous", {bytes(p.velocity_previous)}},
          {"density", {bytes(p.density)}},
          {"density_previous", {bytes(p.density_previous)}},
          {"pressure", {bytes(p.pressure)}},
          {"position_mass", {bytes(position_mass_)}},
          {"pair_state", {bytes(pair_state_)}},
          {"pair_motion", {bytes(pair_motion_)}},
          {"tension_density", {bytes(p.tension_density)}},
          {"density_mean", {bytes(p.density_mean)}},
          {"density_rate", {bytes(d.density_rate)}},
          {"drag_rate", {bytes(d.drag_rate)}},
          {"pressure_over_density2", {bytes(d.pressure_over_density2)}},
          {"tension_over_density2", {bytes(d.tension_over_density2)}},
          {"diffusion_rate", {bytes(d.diffusion_rate)}},
          {"density_gradient", {bytes(d.density_gradient)}},
          {"drag_normal", {bytes(d.drag_normal)}},
          {"nearest_fluid_partner", {bytes(d.nearest_fluid_partner)}},
          {"shift", {bytes(d.shift)}},
          {"fluid_acceleration", {bytes(d.fluid_acceleration)}},
          {"wall_acceleration", {bytes(d.wall_acceleration)}},
          {"cohesion_acceleration", {bytes(d.cohesion_acceleration)}},
          {"adhesion_acceleration", {bytes(d.adhesion_acceleration)}},
          {"acceleration", {bytes(d.acceleration)}},
          {"list", {bytes(list_.rows), bytes(list_.index)}},
          {"clusters", {bytes(clusters_.member), bytes(clusters_.count), bytes(clusters_.row), bytes(clusters_.partner),
                        bytes(pressure_clusters_.member), bytes(pressure_clusters_.count), bytes(pressure_clusters_.row),
                        bytes(pressure_clusters_.partner)}},
          {"cluster_records", {bytes(cluster_records_)}},
          {"cluster_fluid_state", {bytes(cluster_fluid_state_), one(fluid_extremes_)}},
          {"pair_kernel", {bytes(pair_kernel_), one(pair_kernel_valid_)}},
          {"rebuild_request", {one(force_rebuild_)}},
          {"time", {one(time_)}},
          {"step", {one(last_step_.dt), one(last_step_.limit), bytes(limit_counts_)}}};
}

template struct Derivatives<2>;
template struct Derivatives<3>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph::engine
