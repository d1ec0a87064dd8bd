#include "neighbour_list.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <limits>

namespace sph::engine {

namespace {
constexpr std::size_t block_size = 256;  // particles per build block

// Appends the indices of the neighbours `keep` accepts, through a pointer held in a register:
// push_back reloads and stores the vector's end once an entry (perf/RESULTS.md).
template <class Keep>
void append_if(std::vector<std::uint32_t>& to, std::span<const Neighbour> found, Keep keep) {
  const std::size_t size = to.size();
  to.resize(size + found.size());
  std::uint32_t* slot = to.data() + size;
  for (const Neighbour& f : found) *slot = f.index, slot += keep(f);
  to.resize(static_cast<std::size_t>(slot - to.data()));
}
}  // namespace

template <int D>
void build_neighbour_list(const NeighbourSearch<D>& search, std::span<const Vec<D>> x,
                          std::span<const Kind> kind, double narrow_radius, double wide_radius,
                          NeighbourList& out, NeighbourListWorkspace& workspace) {
  const std::size_t n = x.size();
  const double query_radius = std::max(narrow_radius, wide_radius);
  const double narrow2 = narrow_radius * narrow_radius;
  const std::size_t blocks = (n + block_size - 1) / block_size;
  auto& local = workspace.blocks;
  local.resize(blocks);
  // A wall row holds fluid partners only, so a wall particle farther than the narrow radius from
  // the fluid's bounding box has none: its query is skipped (most of a wide wall, away from the drop).
  // Likewise a fluid particle farther than it from the wall's box has no wall partner (the upper
  // half of a drop above a plate): its query among the others is skipped.
  Vec<D> fluid_lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), fluid_hi = -fluid_lo;
  Vec<D> wall_lo = fluid_lo, wall_hi = fluid_hi;
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] == Kind::Fluid) fluid_lo = fluid_lo.cwiseMin(x[i]), fluid_hi = fluid_hi.cwiseMax(x[i]);
    else if (kind[i] == Kind::Wall) wall_lo = wall_lo.cwiseMin(x[i]), wall_hi = wall_hi.cwiseMax(x[i]);
  }
  auto reaches_fluid = [&](const Vec<D>& xi) { return box_gap2<D>(fluid_lo, fluid_hi, xi, xi) < narrow2; };
  auto reaches_wall = [&](const Vec<D>& xi) { return box_gap2<D>(wall_lo, wall_hi, xi, xi) < narrow2; };

  auto& scratch = workspace.scratch;
  scratch.resize(std::max<std::size_t>(scratch.size(), static_cast<std::size_t>(tbb::this_task_arena::max_concurrency())));
  // Pass 1: each block gathers its rows locally (deterministic: a block's content depends only on
  // the points, not on which thread builds it).
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    auto& [found, wide_only] = scratch[static_cast<std::size_t>(tbb::this_task_arena::current_thread_index())];
    auto& blk = local[b];
    const std::size_t first = b * block_size, last = std::min(n, first + block_size);
    blk.rows.resize(last - first);
    blk.index.clear();
    for (std::size_t i = first; i < last; ++i) {
      auto& row = blk.rows[i - first];
      row.begin = row.fluid_begin = row.wide_begin = row.end = blk.index.size();
      if (kind[i] == Kind::Removed) continue;
      // A fluid row: its wall partners within the narrow radius, then its fluid partners out to
      // the wide one, each in the search's order (the order a query among all points gives them).
      // A wall row: its fluid partners within the narrow radius.
      wide_only.clear();
      const bool fluid_row = kind[i] == Kind::Fluid, wide_row = fluid_row && wide_radius > narrow_radius;
      if (!fluid_row && !reaches_fluid(x[i])) continue;
      if (fluid_row && reaches_wall(x[i])) {
        found.clear();
        search.neighbours(i, narrow_radius, found, Among::NotFluid);
        append_if(blk.index, found, [&](const Neighbour& f) { return kind[f.index] == Kind::Wall; });
      }
      found.clear();
      search.neighbours(i, wide_row ? query_radius : narrow_radius, found, Among::Fluid);
      row.fluid_begin = blk.index.size();
      if (wide_row) {
        append_if(blk.index, found, [&](const Neighbour& f) { return f.distance2 < narrow2; });
        append_if(wide_only, found, [&](const Neighbour& f) { return f.distance2 >= narrow2; });
      } else {
        append_if(blk.index, found, [](const Neighbour&) { return true; });
      }
      row.wide_begin = blk.index.size();
      blk.index.insert(blk.index.end(), wide_only.begin(), wide_only.end());
      row.end = blk.index.size();
    }
  });

  std::size_t most_found = 0, most_wide_only = 0;
  for (const auto& [found, wide_only] : scratch)
    most_found = std::max(most_found, found.capacity()), most_wide_only = std::max(most_wide_only, wide_only.capacity());
  for (auto& [found, wide_only] : scratch) found.reserve(most_found), wide_only.reserve(most_wide_only);

  // Pass 2: scan block sizes to global offsets. Pass 3: copy blocks into place.
  auto& block_offset = workspace.block_offset;
  block_offset.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) block_offset[b + 1] = block_offset[b] + local[b].index.size();
  out.rows.resize(n);
  out.index.resize(block_offset[blocks]);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const std::uint64_t base = block_offset[b];
    std::copy(local[b].index.begin(), local[b].index.end(), out.index.begin() + static_cast<std::ptrdiff_t>(base));
    for (std::size_t k = 0; k < local[b].rows.size(); ++k) {
      auto r = local[b].rows[k];
      out.rows[b * block_size + k] = {r.begin + base, r.fluid_begin + base, r.wide_begin + base, r.end + base};
    }
  });
}

template void build_neighbour_list(const NeighbourSearch<2>&, std::span<const Vec<2>>, std::span<const Kind>,
                                   double, double, NeighbourList&, NeighbourListWorkspace&);
template void build_neighbour_list(const NeighbourSearch<3>&, std::span<const Vec<3>>, std::span<const Kind>,
                                   double, double, NeighbourList&, NeighbourListWorkspace&);

}  // namespace sph::engine
