#pragma once
// Neighbour lists in compressed-sparse-row form, serving both cut-offs of the model from one
// rebuild. Each particle's entries are grouped so every pairwise stage reads one contiguous
// segment and never tests a neighbour's kind:
//
//   fluid i:  [ wall j, r < narrow ) [ fluid j, r < narrow ) [ fluid j, narrow ≤ r < wide )
//   wall  i:                         [ fluid j, r < narrow )
//
// The wide segment is built only where a stage gathers through it (Model::needs_wide_list: the
// general cohesion form, the Tait tension routed through W̃, ρ̃); the default cohesion and the
// analyzers of its pairs run on the cluster list, and without the wide segment FluidWide is
// FluidNear.
// Within each segment the partners come in the search's order. (The once-per-pair cohesion
// runs on a cluster list instead: cluster_list.hpp.)
//
// Wall–wall pairs are absent: wall particles do not move, so they add nothing to each other's
// density rate, and cohesion (the wide cut-off) acts between fluid particles only (MODEL.md fact 2).
// The radii include the skin; stages still test the kernel support.
#include <cstdint>
#include <span>
#include <vector>

#include "neighbour_search.hpp"
#include "particles.hpp"

namespace sph::engine {

enum class Segment {
  WallNear,   // wall neighbours within the narrow radius (pressure, wall drag, adhesion)
  FluidNear,  // fluid neighbours within the narrow radius (continuity, pressure, viscosity)
  Near,       // both of the above
  FluidWide,  // fluid neighbours within the wide radius (cohesion forms, ρ̃); fluid rows only
};

struct NeighbourList {
  struct Row {
    std::uint64_t begin, fluid_begin, wide_begin, end;
  };
  std::vector<Row> rows;
  std::vector<std::uint32_t> index;

  std::span<const std::uint32_t> of(std::size_t i, Segment s) const {
    const Row& r = rows[i];
    switch (s) {
      case Segment::WallNear: return {index.data() + r.begin, index.data() + r.fluid_begin};
      case Segment::FluidNear: return {index.data() + r.fluid_begin, index.data() + r.wide_begin};
      case Segment::Near: return {index.data() + r.begin, index.data() + r.wide_begin};
      case Segment::FluidWide: break;
    }
    return {index.data() + r.fluid_begin, index.data() + r.end};
  }
  std::size_t size() const { return rows.size(); }
  std::size_t entries() const { return index.size(); }
};

// What a build gathers before it lays the list out: rows and entries per block of particles,
// each thread's query results. Kept from one build to the next, so a warm rebuild allocates
// nothing: a thread's scratch is a slot of its own (by its arena index), and after each build
// every slot holds room for the largest query any thread has met, so a thread that first joins a
// later build (the scheduler's choice) allocates nothing either.
struct NeighbourListWorkspace {
  struct Block {
    std::vector<NeighbourList::Row> rows;  // offsets local to the block
    std::vector<std::uint32_t> index;
  };
  struct Scratch {
    std::vector<Neighbour> found;  // a query's results
    // A fluid row's wide-only partners, set aside in the pass over the query's results that
    // appends the near ones.
    std::vector<std::uint32_t> wide_only;
  };
  std::vector<Block> blocks;
  std::vector<std::uint64_t> block_offset;
  std::vector<Scratch> scratch;  // one per thread slot of the arena
};

// Builds `out` from `search` (already built over `x` and `kind`): narrow_radius serves the pressure kernel,
// wide_radius (≥ narrow_radius, or 0 for none) the cohesion kernel.
template <int D>
void build_neighbour_list(const NeighbourSearch<D>& search, std::span<const Vec<D>> x,
                          std::span<const Kind> kind, double narrow_radius, double wide_radius,
                          NeighbourList& out, NeighbourListWorkspace& workspace);
template <int D>
void build_neighbour_list(const NeighbourSearch<D>& search, std::span<const Vec<D>> x,
                          std::span<const Kind> kind, double narrow_radius, double wide_radius,
                          NeighbourList& out) {
  NeighbourListWorkspace workspace;
  build_neighbour_list(search, x, kind, narrow_radius, wide_radius, out, workspace);
}

}  // namespace sph::engine
