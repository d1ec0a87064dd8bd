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
// terms). Each thread adds into its own array; collect sums the arrays.
#include <oneapi/tbb/enumerable_thread_specific.h>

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

  // Readies n zero sums for terms and sums no larger than `bound` in magnitude.
  void reset(std::size_t n, double bound) {
    if (!(bound > 0.0) || !std::isfinite(bound)) throw std::invalid_argument("FixedPointSum: bound must be finite and > 0");
    n_ = n;
    scale_ = std::ldexp(1.0, 62 - std::ilogb(bound) - 1);  // bound · scale < 2^62
    inverse_scale_ = 1.0 / scale_;
    for (Part& part : parts_) part.assign(n, Row{});
  }
  double resolution() const { return inverse_scale_; }

  // This thread's sums (zero after reset).
  Part& local() {
    Part& part = parts_.local();
    if (part.size() != n_) part.assign(n_, Row{});
    return part;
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
      for (const Part& part : parts_)
        if (part.size() == n_)
          for (std::size_t k = 0; k < count; ++k)
            for (int d = 0; d < D; ++d) total[k][d] += part[first + k][d];
      for (std::size_t k = 0; k < count; ++k)
        for (int d = 0; d < D; ++d) out[first + k][d] = static_cast<double>(total[k][d]) * inverse_scale_;
    }
  }

 private:
  std::size_t n_ = 0;
  double scale_ = 1.0, inverse_scale_ = 1.0;
  tbb::enumerable_thread_specific<Part> parts_;
};

}  // namespace sph::engine
