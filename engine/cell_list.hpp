#pragma once
// Cell-list neighbour search: points binned into cells of edge half the largest query radius
// (counting sort, stable: each cell lists its fluid points in ascending index, then the others in
// ascending index, so a query among one kind reads one contiguous run per cell). A query scans the
// cells within ceil(radius / cell) of the point's own, skipping those whose nearest point is out
// of reach: with half-radius cells that visits about 40% fewer candidates than radius-sized ones.
// The candidates of a cell are tested 8 at a time (kernels/simd.hpp) and returned in cell order.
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
  std::vector<std::uint32_t> cell_start_;  // points of cell c: sorted_[cell_start_[c] .. cell_start_[c+1])
  std::vector<std::uint32_t> others_start_;  // its fluid points end, the others begin, at others_start_[c]
  std::vector<std::uint32_t> sorted_;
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
