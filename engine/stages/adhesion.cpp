#include "adhesion.hpp"

#include "attraction.hpp"

namespace sph::engine {

template <int D>
void adhesion(IndexRange range, const NeighbourList& list, const kernels::CubicSpline<D>& W_adhesion,
              double k_adhesion, std::span<const Kind> kind, std::span<const Vec<D>> position,
              std::span<const double> mass, std::span<Vec<D>> acceleration) {
  attraction<D>(range, list, Segment::WallNear, W_adhesion, k_adhesion, kind, position, mass,
                acceleration);
}

template void adhesion<2>(IndexRange, const NeighbourList&, const kernels::CubicSpline<2>&, double,
                          std::span<const Kind>, std::span<const Vec<2>>, std::span<const double>,
                          std::span<Vec<2>>);
template void adhesion<3>(IndexRange, const NeighbourList&, const kernels::CubicSpline<3>&, double,
                          std::span<const Kind>, std::span<const Vec<3>>, std::span<const double>,
                          std::span<Vec<3>>);

}  // namespace sph::engine
