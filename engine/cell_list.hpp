#pragma once
// Cell-list neighbour search: points binned into cells of edge half the largest query radius
// (counting sort, stable): the fluid points first, cell by cell in the grid's linear order (x
// fastest), each cell's in ascending index, then the others the same way. A query scans the cells
// within ceil(radius / cell) of the point's own, skipping those whose nearest point is out of
// reach: with half-radius cells that visits about 40% fewer candidates than radius-sized ones.
// The cells in reach along x in one row are consecutive, so a query among one kind reads each row
// as one contiguous strip instead of cell by cell: for a point at its cell's centre 5 strips in 2D
// instead of 21 cells, 21 in 3D instead of 81. The candidates are tested 8 at a time
// (kernels/simd.hpp) and returned in strip order; a query among all returns each strip's fluid
// points, then its others.
#include <array>
#include <optional>

#include "cell_grid.hpp"
#include "neighbour_search.hpp"

namespace sph::engine {

template <int D>
class CellListSearch final : public NeighbourSearch<D> {
 public:
  // The grid the points were binned on (bounding box of the points, padded by one cell).
  const CellGrid<D>& grid() const { return *grid_; }

 private:
  void do_build(std::span<const Vec<D>> points, double max_radius, std::span<const Kind> kind) override;
  void do_neighbours(std::size_t i, double radius, Among among, std::vector<Neighbour>& out) const override;

  std::span<const Vec<D>> points_;
  std::optional<CellGrid<D>> grid_;
  Vec<D> origin_;  // lower corner of cell (0, ..., 0)
  // Fluid points of cell c: sorted_[fluid_start_[c] .. fluid_start_[c + 1]); the others:
  // sorted_[others_start_[c] .. others_start_[c + 1]), all after the last fluid point.
  std::vector<std::uint32_t> fluid_start_, others_start_;
  std::vector<std::uint32_t> sorted_;  // padded by a batch, so a batch reads all its lanes' indices
  std::vector<std::uint32_t> rank_;    // i's place in sorted_
  // points_[sorted_[k]] coordinate by coordinate, so a query reads 8 candidates with one load a
  // coordinate and tests them in one batch
  std::array<std::vector<double>, D> sorted_coordinates_;
  std::vector<std::uint32_t> cell_of_, fill_;  // counting-sort scratch, kept between builds
};

// The bounding box of `points`, padded by `pad` on every side (a box of half-width pad for none).
template <int D>
std::pair<Vec<D>, Vec<D>> bounding_box(std::span<const Vec<D>> points, double pad);

extern template class CellListSearch<2>;
extern template class CellListSearch<3>;

}  // namespace sph::engine
