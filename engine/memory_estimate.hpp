#pragma once
// What a run will hold in memory, estimated before anything large is allocated: from the particle
// counts and the model's kernel supports at the initial spacing. A fluid row of the neighbour list
// holds the lattice points within the list radius (support + skin) of the widest kernel it serves
// (the cohesion's only where the list keeps the wide segment: Model::needs_wide_list), a wall row
// the fluid half of the pressure kernel's ball; entries are 4-byte indices, rows 32 bytes; the
// cohesion's cluster list one 4-byte partner per cluster pair; the build workspace holds a second
// copy of the entries; kick-drift-kick keeps one 8-byte pair kernel per near entry; the particles
// are held twice (their arrays and the rebuild's spare copy) beside the stages' per-particle
// arrays and, with cohesion, a D-vector of fixed-point sums per particle and thread. The counts
// are an interior particle's, an upper bound on a drop's average (a drop's surface particles have
// fewer partners).
#include <cstddef>
#include <optional>
#include <string>

#include "model.hpp"

namespace sph::engine {

struct MemoryEstimate {
  int dim = 3;
  std::size_t fluid = 0, wall = 0;
  double fluid_near = 0, fluid_wide = 0, wall_near = 0;  // list entries per row
  double entries = 0;                                    // list entries in all
  double cluster_pairs = 0;                              // the cohesion's cluster list, cj ≥ ci
  double particle_bytes = 0, list_bytes = 0, workspace_bytes = 0, cache_bytes = 0;
  double total_bytes() const { return particle_bytes + list_bytes + workspace_bytes + cache_bytes; }
};

template <int D>
MemoryEstimate estimate_memory(std::size_t fluid, std::size_t wall, const Model& model);

// The memory a run may use, in bytes: $SPHDROP_MEMORY_LIMIT where set (a job's share of a node,
// which MemAvailable does not know), else MemAvailable of /proc/meminfo; none where neither can be
// read.
std::optional<double> available_memory();

// The estimate as lines for a person: counts, entries, bytes by part, and the total against
// `available` where known.
std::string describe(const MemoryEstimate& estimate, std::optional<double> available);

}  // namespace sph::engine
