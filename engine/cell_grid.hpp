#pragma once
// A uniform grid of cubic cells over the domain box: the basis of the spatial sort (particles in
// Morton order of their cell) and of the cell-list neighbour search.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "vec.hpp"

namespace sph::engine {

template <int D>
class CellGrid {
 public:
  using Cell = std::array<int, D>;

  // The grid covers [lo, hi] with cells of edge at least `min_cell_size`.
  CellGrid(const Vec<D>& lo, const Vec<D>& hi, double min_cell_size);

  double cell_size() const { return cell_size_; }
  const Cell& dims() const { return dims_; }
  std::size_t cell_count() const { return cell_count_; }

  // The cell holding x; points outside the box are clamped to the boundary cells, which keeps the
  // search correct (only slower) for a particle that strays before a guard catches it.
  Cell cell_of(const Vec<D>& x) const;
  std::size_t linear(const Cell& c) const;
  static std::uint64_t morton(const Cell& c);

 private:
  Vec<D> lo_;
  double cell_size_, inv_cell_size_;
  Cell dims_;
  std::size_t cell_count_;
};

// The order that sorts particles by the Morton key of their cell, ties broken by id, so the
// result is the same whatever the thread count. Apply it with Particles::permute. The
// workspace form writes into `order` through `keys`, both reused from one call to the next.
struct MortonKey {
  std::uint64_t cell;
  std::uint32_t id, index;
  bool operator<(const MortonKey& o) const { return cell != o.cell ? cell < o.cell : id < o.id; }
};
template <int D>
void spatial_order(const CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const std::uint32_t> id,
                   std::vector<MortonKey>& keys, std::vector<std::uint32_t>& order);
template <int D>
std::vector<std::uint32_t> spatial_order(const CellGrid<D>& grid, std::span<const Vec<D>> x,
                                         std::span<const std::uint32_t> id) {
  std::vector<MortonKey> keys;
  std::vector<std::uint32_t> order;
  spatial_order(grid, x, id, keys, order);
  return order;
}

extern template class CellGrid<2>;
extern template class CellGrid<3>;

}  // namespace sph::engine
