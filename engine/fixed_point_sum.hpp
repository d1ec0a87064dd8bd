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
// terms). Each thread adds into its own arrays (per_thread_arrays.hpp; one array a coordinate, so
// that 8 consecutive sums take one vector add); `total` sums the threads' arrays.
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "batch_vec.hpp"
#include "per_thread_arrays.hpp"

namespace sph::engine {

template <int D>
class FixedPointSum {
 public:
  using Part = typename PerThreadArrays<std::int64_t, D>::Part;

  // Readies n zero sums for terms and sums no larger than `bound` in magnitude. A bound below
  // 2^-900 (all terms zero, say) is raised to it, so that the scale stays finite.
  void reset(std::size_t n, double bound) {
    if (!(bound >= 0.0) || !std::isfinite(bound)) throw std::invalid_argument("FixedPointSum: bound must be finite and >= 0");
    scale_ = std::ldexp(1.0, 62 - std::ilogb(std::max(bound, 0x1p-900)) - 1);  // bound · scale < 2^62
    inverse_scale_ = 1.0 / scale_;
    parts_.reset(n, 0);
  }
  double resolution() const { return inverse_scale_; }

  // This thread's sums (zero after reset).
  Part& local() { return parts_.local(); }

  void add(Part& part, std::size_t i, const Vec<D>& v) const {
    // std::round's integer, exact in int64 below 2^63: llround's value without its libm call
    // (3% of the dam break's time).
    for (int d = 0; d < D; ++d) part[static_cast<std::size_t>(d)][i] += static_cast<std::int64_t>(std::round(v[d] * scale_));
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
    parts_.for_each_written([&](const Part& part) {
      for (int d = 0; d < D; ++d) sum[static_cast<std::size_t>(d)] += part[static_cast<std::size_t>(d)][i];
    });
    Vec<D> out;
    for (int d = 0; d < D; ++d) out[d] = static_cast<double>(sum[static_cast<std::size_t>(d)]) * inverse_scale_;
    return out;
  }

 private:
  double scale_ = 1.0, inverse_scale_ = 1.0;
  PerThreadArrays<std::int64_t, D> parts_;
};

}  // namespace sph::engine
