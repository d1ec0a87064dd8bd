#pragma once
// Per-particle vector sums that many threads add into in any order, with the same bits whatever
// the order: each term is rounded once to a fixed-point integer (int64, a power-of-two scale) and
// integers add associatively. This is what lets a pair term be evaluated once for both particles
// (cluster_loop.hpp) without atomics and still give results independent of the
// thread count, as the fixed-point force sums of AMBER's and GROMACS's GPU codes do.
//
// The scale is the largest power of two for which `bound` (no term and no partial sum exceeds
// it in magnitude) stays below 2^62: the resolution is then bound · 2^-62, so a term carries
// about the rounding error a double sum of the same terms would (terms much smaller than
// the bound lose relative precision; the sums that matter here are dominated by their largest
// terms). Each thread adds into its own arrays (one per thread slot of the task arena, allocated
// once; one array a coordinate, so that 8 consecutive sums take one vector add); `total` sums
// the threads' arrays.
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "aligned_vector.hpp"
#include "batch_vec.hpp"

namespace sph::engine {

template <int D>
class FixedPointSum {
 public:
  using Part = std::array<AlignedVector<std::int64_t>, D>;  // part[d][i], 8 lanes a cache line

  // Readies n zero sums for terms and sums no larger than `bound` in magnitude. Every thread's
  // part is allocated here, on the first call (and when n grows past what it held), never inside
  // a step's loops.
  void reset(std::size_t n, double bound) {
    if (!(bound > 0.0) || !std::isfinite(bound)) throw std::invalid_argument("FixedPointSum: bound must be finite and > 0");
    scale_ = std::ldexp(1.0, 62 - std::ilogb(bound) - 1);  // bound · scale < 2^62
    inverse_scale_ = 1.0 / scale_;
    const auto threads = static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
    if (parts_.size() != threads) parts_.assign(threads, Slot{});
    for (Slot& slot : parts_)
      for (auto& sums : slot.sums)
        if (sums.size() != n) sums.resize(n), slot.used = true;  // within the capacity once warm
    for (Slot& slot : parts_)
      if (slot.used) {
        for (auto& sums : slot.sums) std::fill(sums.begin(), sums.end(), 0);
        slot.used = false;
      }
  }
  double resolution() const { return inverse_scale_; }

  // This thread's sums (zero after reset).
  Part& local() {
    Slot& slot = parts_.at(static_cast<std::size_t>(std::max(0, tbb::this_task_arena::current_thread_index())));
    slot.used = true;
    return slot.sums;
  }

  void add(Part& part, std::size_t i, const Vec<D>& v) const {
    for (int d = 0; d < D; ++d) part[static_cast<std::size_t>(d)][i] += std::llround(v[d] * scale_);
  }
  // part[·][first + l] += v's lane l for the 8 lanes (lanes that hold no term hold zero).
  void add_lanes(Part& part, std::size_t first, const BatchVec<D>& v) const {
    using Integers = stdx::rebind_simd_t<std::int64_t, Batch>;
    for (int d = 0; d < D; ++d) {
      std::int64_t* sums = part[static_cast<std::size_t>(d)].data() + first;
      const Integers q = stdx::static_simd_cast<Integers>(stdx::round(v[d] * scale_));  // as llround
      (Integers(sums, stdx::element_aligned) + q).copy_to(sums, stdx::element_aligned);
    }
  }

  // The sum for i, over every thread's part.
  Vec<D> total(std::size_t i) const {
    std::array<std::int64_t, D> sum{};
    for (const Slot& slot : parts_)
      if (slot.used)
        for (int d = 0; d < D; ++d) sum[static_cast<std::size_t>(d)] += slot.sums[static_cast<std::size_t>(d)][i];
    Vec<D> out;
    for (int d = 0; d < D; ++d) out[d] = static_cast<double>(sum[static_cast<std::size_t>(d)]) * inverse_scale_;
    return out;
  }

 private:
  struct Slot {
    Part sums;
    bool used = true;  // written since the last reset (each slot by its own thread only)
  };
  double scale_ = 1.0, inverse_scale_ = 1.0;
  std::vector<Slot> parts_;  // one per thread slot of the task arena
};

}  // namespace sph::engine
