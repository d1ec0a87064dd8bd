#pragma once
// Per-particle vector sums that many threads add into in any order, with the same bits whatever
// the order: each term is rounded once to a fixed-point integer (int64, a power-of-two scale) and
// integers add associatively. This is what lets a pair term be evaluated once for both particles
// (pair_loop.hpp, exchange_pairs) without atomics and still give results independent of the
// thread count, as the fixed-point force sums of AMBER's and GROMACS's GPU codes do.
//
// The scale is the largest power of two for which `bound` (no term and no partial sum exceeds
// it in magnitude) stays below 2^62: the resolution is then bound · 2^-62, so a term carries
// about the rounding error a double sum of the same terms would (terms much smaller than
// the bound lose relative precision; the sums that matter here are dominated by their largest
// terms). Each thread adds into its own array (one per thread slot of the task arena, allocated
// once); collect sums the arrays.
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "batch_vec.hpp"
#include "neighbour_search.hpp"

namespace sph::engine {

template <int D>
class FixedPointSum {
 public:
  using Row = std::array<std::int64_t, D>;
  using Part = std::vector<Row>;

  // Readies n zero sums for terms and sums no larger than `bound` in magnitude. Every thread's
  // part is allocated here, on the first call (and when n changes), never inside a step's loops.
  void reset(std::size_t n, double bound) {
    if (!(bound > 0.0) || !std::isfinite(bound)) throw std::invalid_argument("FixedPointSum: bound must be finite and > 0");
    scale_ = std::ldexp(1.0, 62 - std::ilogb(bound) - 1);  // bound · scale < 2^62
    inverse_scale_ = 1.0 / scale_;
    const auto threads = static_cast<std::size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
    if (parts_.size() != threads || n != n_) parts_.assign(threads, Slot{Part(n), true});
    n_ = n;
    for (Slot& slot : parts_)
      if (slot.used) std::fill(slot.sums.begin(), slot.sums.end(), Row{}), slot.used = false;
  }
  double resolution() const { return inverse_scale_; }

  // This thread's sums (zero after reset).
  Part& local() {
    Slot& slot = parts_.at(static_cast<std::size_t>(std::max(0, tbb::this_task_arena::current_thread_index())));
    slot.used = true;
    return slot.sums;
  }

  void add(Part& part, std::size_t i, const Vec<D>& v) const {
    for (int d = 0; d < D; ++d) part[i][d] += std::llround(v[d] * scale_);
  }
  // part[j[l]] += v's lane l, for the lanes in `mask`. Lanes outside it add zero (no branch on
  // the mask, whose pattern at the support's edge is unpredictable; padding lanes repeat a valid j).
  void scatter(Part& part, const std::array<std::uint32_t, batch_lanes>& j, const BatchMask& mask,
               const BatchVec<D>& v) const {
    using Integers = stdx::rebind_simd_t<std::int64_t, Batch>;
    std::array<std::array<std::int64_t, batch_lanes>, D> q;
    for (int d = 0; d < D; ++d) {
      Batch scaled = stdx::round(v[d] * scale_);
      stdx::where(!mask, scaled) = 0.0;
      stdx::static_simd_cast<Integers>(scaled).copy_to(q[d].data(), stdx::element_aligned);
    }
    for (std::size_t l = 0; l < batch_lanes; ++l)
      for (int d = 0; d < D; ++d) part[j[l]][d] += q[d][l];
  }

  // out[i] = the sum for i, over every thread's part (a chunk of particles at a time, so that
  // each part is read as a stream).
  void collect(IndexRange range, std::span<Vec<D>> out) const {
    constexpr std::size_t chunk = 64;
    for (std::size_t first = range.begin; first < range.end; first += chunk) {
      const std::size_t count = std::min(chunk, range.end - first);
      std::array<Row, chunk> total{};
      for (const Slot& slot : parts_)
        if (slot.used)
          for (std::size_t k = 0; k < count; ++k)
            for (int d = 0; d < D; ++d) total[k][d] += slot.sums[first + k][d];
      for (std::size_t k = 0; k < count; ++k)
        for (int d = 0; d < D; ++d) out[first + k][d] = static_cast<double>(total[k][d]) * inverse_scale_;
    }
  }

 private:
  struct Slot {
    Part sums;
    bool used;  // written since the last reset (each slot by its own thread only)
  };
  std::size_t n_ = 0;
  double scale_ = 1.0, inverse_scale_ = 1.0;
  std::vector<Slot> parts_;  // one per thread slot of the task arena
};

}  // namespace sph::engine
