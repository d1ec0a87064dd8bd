#pragma once
// Fixed-size vectors for positions, velocities and accelerations. Units: SI throughout
// (m, s, kg, Pa), stated once here and assumed everywhere in engine/ and scenarios/.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace sph::engine {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// The squared distance between two axis-aligned boxes, 0 where they overlap (a point is a box
// with lo = hi): the prune of the cluster list and of the rebuild's wall queries.
template <int D>
inline double box_gap2(const Vec<D>& lo_a, const Vec<D>& hi_a, const Vec<D>& lo_b, const Vec<D>& hi_b) {
  return (lo_b - hi_a).cwiseMax(lo_a - hi_b).cwiseMax(0.0).squaredNorm();
}

// A contiguous range of sorted particle indices: the unit a stage works on. Stages see only this,
// never the scheduler that split the work.
struct IndexRange {
  std::size_t begin, end;
};

}  // namespace sph::engine
