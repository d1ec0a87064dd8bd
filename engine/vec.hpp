#pragma once
// Fixed-size vectors for positions, velocities and accelerations. Units: SI throughout
// (m, s, kg, Pa), stated once here and assumed everywhere in engine/ and scenarios/.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace sph::engine {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// A contiguous range of sorted particle indices: the unit a stage works on. Stages see only this,
// never the scheduler that split the work.
struct IndexRange {
  std::size_t begin, end;
};

}  // namespace sph::engine
