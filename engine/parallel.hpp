#pragma once
// Parallel loops over blocks of sorted particles. Every stage runs through for_blocks; every
// reduction through reduce_blocks, whose deterministic split makes sums independent of the
// thread count (oneTBB's parallel_deterministic_reduce).
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include "vec.hpp"

namespace sph::engine {

// Particles per block: ~100 particles × ~400 wide neighbours keeps a block's neighbour data
// within L2 while leaving enough blocks for load balance.
inline constexpr std::size_t block_particles = 128;

// Clusters (cluster_list.hpp, up to 8 particles each) per block of a loop over clusters.
inline constexpr std::size_t block_clusters = 16;

template <class Stage>
void for_blocks(std::size_t n, std::size_t grain, Stage&& stage) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { stage(IndexRange{r.begin(), r.end()}); });
}
template <class Stage>
void for_blocks(std::size_t n, Stage&& stage) {
  for_blocks(n, block_particles, stage);
}

template <class T, class Body, class Join>
T reduce_blocks(std::size_t n, T identity, Body&& body, Join&& join) {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, n, block_particles), identity,
      [&](const tbb::blocked_range<std::size_t>& r, T acc) {
        return join(acc, body(IndexRange{r.begin(), r.end()}));
      },
      join);
}

}  // namespace sph::engine
