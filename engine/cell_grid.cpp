#include "cell_grid.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph::engine {

template <int D>
CellGrid<D>::CellGrid(const Vec<D>& lo, const Vec<D>& hi, double min_cell_size)
    : lo_(lo), cell_size_(min_cell_size), inv_cell_size_(1.0 / min_cell_size) {
  if (!(min_cell_size > 0.0)) throw std::invalid_argument("CellGrid: cell size must be positive");
  cell_count_ = 1;
  for (int d = 0; d < D; ++d) {
    const double extent = hi[d] - lo[d];
    if (!(extent > 0.0)) throw std::invalid_argument("CellGrid: empty domain box");
    dims_[d] = std::max(1, static_cast<int>(std::floor(extent * inv_cell_size_)));
    cell_count_ *= static_cast<std::size_t>(dims_[d]);
  }
  if (cell_count_ > (std::size_t{1} << 31))
    throw std::invalid_argument("CellGrid: more than 2^31 cells; the domain is too large for dx");
}

template <int D>
typename CellGrid<D>::Cell CellGrid<D>::cell_of(const Vec<D>& x) const {
  Cell c;
  for (int d = 0; d < D; ++d) {
    const int k = static_cast<int>(std::floor((x[d] - lo_[d]) * inv_cell_size_));
    c[d] = std::clamp(k, 0, dims_[d] - 1);
  }
  return c;
}

template <int D>
std::size_t CellGrid<D>::linear(const Cell& c) const {
  std::size_t index = 0;
  for (int d = D - 1; d >= 0; --d) index = index * static_cast<std::size_t>(dims_[d]) + c[d];
  return index;
}

template <int D>
std::uint64_t CellGrid<D>::morton(const Cell& c) {
  constexpr int bits = 64 / D;
  std::uint64_t key = 0;
  for (int b = 0; b < bits; ++b)
    for (int d = 0; d < D; ++d)
      key |= ((static_cast<std::uint64_t>(c[d]) >> b) & 1u) << (b * D + d);
  return key;
}

template <int D>
void spatial_order(const CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const std::uint32_t> id,
                   std::vector<MortonKey>& keys, std::vector<std::uint32_t>& order) {
  keys.resize(x.size());
  tbb::parallel_for(std::size_t{0}, x.size(), [&](std::size_t i) {
    keys[i] = {CellGrid<D>::morton(grid.cell_of(x[i])), id[i], static_cast<std::uint32_t>(i)};
  });
  tbb::parallel_sort(keys.begin(), keys.end());  // keys are unique: the order is deterministic
  order.resize(x.size());
  for (std::size_t n = 0; n < keys.size(); ++n) order[n] = keys[n].index;
}

template class CellGrid<2>;
template class CellGrid<3>;
template void spatial_order(const CellGrid<2>&, std::span<const Vec<2>>, std::span<const std::uint32_t>,
                            std::vector<MortonKey>&, std::vector<std::uint32_t>&);
template void spatial_order(const CellGrid<3>&, std::span<const Vec<3>>, std::span<const std::uint32_t>,
                            std::vector<MortonKey>&, std::vector<std::uint32_t>&);

}  // namespace sph::engine
