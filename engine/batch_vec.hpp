#pragma once
// A D-vector of batches: x_ij, v_ij and ∇W for 8 pairs at once, component by component (a
// structure of arrays in registers). Just the operations the pair terms use.
#include <array>

#include "kernels/simd.hpp"
#include "vec.hpp"

namespace sph::engine {

using kernels::Batch;
using kernels::batch_lanes;
using kernels::BatchMask;
using kernels::lane_sum;
namespace stdx = kernels::stdx;

template <int D>
struct BatchVec {
  std::array<Batch, D> c{};

  BatchVec() = default;
  BatchVec(const Vec<D>& v) {  // NOLINT: a particle's own vector, broadcast to every lane
    for (int d = 0; d < D; ++d) c[d] = Batch(v[d]);
  }
  explicit BatchVec(const Batch& b) requires(D == 1) { c[0] = b; }  // a batch of scalars
  Batch& operator[](int d) { return c[d]; }
  const Batch& operator[](int d) const { return c[d]; }

  Batch dot(const BatchVec& b) const {
    Batch s = c[0] * b.c[0];
    for (int d = 1; d < D; ++d) s += c[d] * b.c[d];
    return s;
  }
  Batch squaredNorm() const { return dot(*this); }

  BatchVec& operator+=(const BatchVec& b) {
    for (int d = 0; d < D; ++d) c[d] += b.c[d];
    return *this;
  }
  friend BatchVec operator+(BatchVec a, const BatchVec& b) { return a += b; }
  friend BatchVec operator-(BatchVec a, const BatchVec& b) {
    for (int d = 0; d < D; ++d) a.c[d] -= b.c[d];
    return a;
  }
  friend BatchVec operator*(const Batch& s, BatchVec v) {
    for (int d = 0; d < D; ++d) v.c[d] *= s;
    return v;
  }
};

template <int D>
inline Vec<D> lane_sum(const BatchVec<D>& v) {
  Vec<D> s;
  for (int d = 0; d < D; ++d) s[d] = lane_sum(v[d]);
  return s;
}

}  // namespace sph::engine
