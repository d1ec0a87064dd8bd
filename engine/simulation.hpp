#pragma once
// The simulation: particle state, the per-step derivatives, the neighbour list and the task
// graph that advances them. The graph is assembled from the model: a stage the scene does not
// need (no wall, no gravity, no cohesion, no adhesion, no ρ̃) has no node.
#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <span>
#include <string>

#include "aligned_vector.hpp"
#include "cluster_list.hpp"
#include "stages/fluid_forces.hpp"
#include "fixed_point_sum.hpp"
#include "io/binary_stream.hpp"
#include "model.hpp"
#include "neighbour_rebuild.hpp"
#include "pair_loop.hpp"
#include "particles.hpp"
#include "stages/time_step.hpp"
#include "task_graph.hpp"

namespace sph::engine {

// What the stages compute each step from the state; not carried between steps except by the
// kick-drift-kick integrator, which opens a step with the previous step's values.
template <int D>
struct Derivatives {
  std::vector<double> density_rate;         // dρ/dt (eq. 1), kg/(m³ s)
  std::vector<double> drag_rate;            // λ of the implicit wall drag, 1/s
  std::vector<double> pressure_over_density2;  // p/ρ² per particle (m⁵/(kg s²)), for eq. 2
  std::vector<double> tension_over_density2;   // min(p, 0)/ρ², where the model routes or corrects tension
  std::vector<double> diffusion_rate;          // δ-SPH dρ/dt, kg/(m³ s), where the model diffuses density
  std::vector<Vec<D>> density_gradient;     // δ-SPH's renormalised ⟨∇ρ⟩ (Antuono form), kg/m⁴
  std::vector<Vec<D>> drag_normal;          // the wall's unit normal, where the drag is tangential only
  std::vector<double> nearest_fluid_partner;   // distance to the nearest fluid partner within the pressure kernel, m
  std::vector<Vec<D>> shift;                // particle shifting's displacement at the end of the step, m
  std::vector<Vec<D>> fluid_acceleration;   // pressure + viscosity between fluid particles (+ g)
  std::vector<Vec<D>> wall_acceleration;    // wall pressure (+ explicit wall drag)
  std::vector<Vec<D>> cohesion_acceleration;
  std::vector<Vec<D>> adhesion_acceleration;
  std::vector<Vec<D>> acceleration;         // their sum
  void resize(std::size_t n);
  template <class F>
  void for_each_array(F&& f) {
    f(density_rate), f(drag_rate), f(pressure_over_density2), f(tension_over_density2), f(diffusion_rate),
        f(nearest_fluid_partner), f(density_gradient), f(drag_normal), f(shift), f(fluid_acceleration), f(wall_acceleration), f(cohesion_acceleration), f(adhesion_acceleration),
        f(acceleration);
  }
};

template <int D>
class Simulation {
 public:
  Simulation(Particles<D> particles, const Model& model);
  ~Simulation();

  // One pass of the graph: one time step (the first kick-drift-kick pass only evaluates forces).
  void step();

  double time() const { return time_; }
  std::size_t steps() const { return steps_; }
  const TimeStep& last_step() const { return last_step_; }
  const std::array<std::size_t, criterion_count>& limit_counts() const { return limit_counts_; }
  std::size_t removed() const { return removed_; }
  std::size_t rebuilds() const { return rebuild_.rebuilds(); }

  const Particles<D>& particles() const { return particles_; }
  const Derivatives<D>& derivatives() const { return derivatives_; }
  const NeighbourList& neighbours() const { return list_; }
  // The fluid particles' clusters and their partners within the cohesion's support + skin; empty
  // without cohesion.
  const ClusterList& clusters() const { return clusters_; }
  // The same clusters with their partners within the pressure kernel's support + skin.
  const ClusterList& pressure_clusters() const { return pressure_clusters_; }
  const Model& model() const { return model_; }
  // Scenes may change the wall viscosity between steps (spreading → recoil).
  void set_wall_viscosity(double nu_wall) { model_.wall_viscosity = nu_wall; }
  // Checkpoints: the whole state, so that a resumed run continues bit for bit (the particle order,
  // the neighbour list and its reference positions, the per-pair kernel cache, the step counters).
  void save(io::BinaryWriter& out) const;
  void load(io::BinaryReader& in);

  // Test hook for the guards: poisons one particle's velocity before the given step.
  void inject_nan_at_step(std::size_t step) { nan_step_ = step; }

  const TaskGraph& graph() const { return graph_; }
  TaskGraph& graph() { return graph_; }
  // Every field the stages declare (TaskGraph::Access), by name, as the bytes that hold it: for
  // the test that checks each stage's declared writes against what its body changes.
  std::map<std::string, std::vector<std::span<const std::byte>>> declared_fields() const;

 private:
  void build_graph();
  void check_finite(const char* stage, const char* field, std::span<const double> values, int width) const;
  void check_domain(const char* stage);
  void build_clusters();
  std::string describe(std::size_t i) const;

  Particles<D> particles_;
  Derivatives<D> derivatives_;
  Model model_;
  NeighbourList list_;
  NeighbourRebuild<D> rebuild_;
  std::vector<double> pair_kernel_;  // W per list entry, kept by the density drift between rebuilds
  // The fluid particles' cluster lists, built with the neighbour list from the same positions:
  // the cohesion's (in every cohesion scene: the once-per-pair cohesion and the analyzers of the
  // cohesion's pairs read it) and the pressure kernel's (the fluid forces'); the clusters' packed
  // positions and masses, the fluid forces' packed fields and their extremes; the sums.
  double cluster_edge_ = 0.0;  // m: 8^(1/D) particle spacings
  ClusterList clusters_, pressure_clusters_;
  ClusterListWorkspace<D> cluster_workspace_;
  AlignedVector<ClusterRecord<D>> cluster_records_;
  AlignedVector<ClusterFluidState<D>> cluster_fluid_state_;
  FluidExtremes fluid_extremes_;
  FixedPointSum<D> cohesion_sums_;
  FluidForceSums<D> fluid_force_sums_;
  AlignedVector<PositionMass> position_mass_;  // x and m packed for the loops that read only those
  AlignedVector<PairState> pair_state_;        // x, V, ρ_diffused, m, ρ, p/ρ² packed for the gradient and wall loops
  AlignedVector<PairMotion<D>> pair_motion_;   // v and ⟨∇ρ⟩ packed for Verlet's wall continuity
  bool pair_kernel_valid_ = false;
  TaskGraph graph_;
  double time_ = 0.0;
  std::size_t steps_ = 0;
  TimeStep last_step_{0.0, Criterion::Acoustic};
  std::array<std::size_t, criterion_count> limit_counts_{};
  std::size_t removed_ = 0;
  bool force_rebuild_ = true;
  std::size_t nan_step_ = 0;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace sph::engine
