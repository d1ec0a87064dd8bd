#pragma once
// Per-particle minima that many threads fold values into, each into its own part
// (per_thread_arrays.hpp): a minimum does not depend on the order, so the result is the same
// whatever the thread count. The once-per-pair fluid forces find each particle's nearest fluid
// partner with it.
#include <cstddef>
#include <limits>

#include "batch_vec.hpp"
#include "per_thread_arrays.hpp"

namespace sph::engine {

class ThreadMinimum {
 public:
  using Part = PerThreadArrays<double, 1>::Part;

  // Readies n minima of nothing yet (+∞).
  void reset(std::size_t n) { parts_.reset(n, std::numeric_limits<double>::infinity()); }
  Part& local() { return parts_.local(); }

  void fold(Part& part, std::size_t i, double value) const { part[0][i] = std::min(part[0][i], value); }
  // part[first + l] = min(part[first + l], lane l of v) for the 8 lanes.
  void fold_lanes(Part& part, std::size_t first, const Batch& v) const {
    double* entries = part[0].data() + first;
    stdx::min(Batch(entries, stdx::element_aligned), v).copy_to(entries, stdx::element_aligned);
  }

  // The minimum for i over every thread's part (+∞ where nothing was folded in).
  double smallest(std::size_t i) const {
    double out = std::numeric_limits<double>::infinity();
    parts_.for_each_written([&](const Part& part) { out = std::min(out, part[0][i]); });
    return out;
  }

 private:
  PerThreadArrays<double, 1> parts_;
};

}  // namespace sph::engine
