#include "cell_list.hpp"

#include <cmath>

namespace sph::engine {

template <int D>
std::pair<Vec<D>, Vec<D>> bounding_box(std::span<const Vec<D>> points, double pad) {
  if (points.empty()) return {Vec<D>::Constant(-pad), Vec<D>::Constant(pad)};
  Vec<D> lo = points[0], hi = points[0];
  for (const auto& x : points) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  return {lo.array() - pad, hi.array() + pad};
}

template <int D>
void CellListSearch<D>::build(std::span<const Vec<D>> points, double max_radius) {
  points_ = points;
  const auto [lo, hi] = bounding_box<D>(points, max_radius);
  grid_.emplace(lo, hi, max_radius);
  const std::size_t cells = grid_->cell_count();
  cell_start_.assign(cells + 1, 0);
  std::vector<std::uint32_t> cell_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cell_of[i] = static_cast<std::uint32_t>(grid_->linear(grid_->cell_of(points[i])));
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(points.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i)
    sorted_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

template <int D>
void CellListSearch<D>::neighbours(std::size_t i, double radius,
                                   std::vector<std::uint32_t>& out) const {
  const Vec<D>& xi = points_[i];
  const double r2 = radius * radius;
  const int reach = static_cast<int>(std::ceil(radius / grid_->cell_size()));
  const auto home = grid_->cell_of(xi);
  const auto& dims = grid_->dims();
  std::array<int, D> lo, hi;
  for (int d = 0; d < D; ++d) lo[d] = std::max(0, home[d] - reach), hi[d] = std::min(dims[d] - 1, home[d] + reach);

  auto scan_cell = [&](const std::array<int, D>& c) {
    const std::size_t cell = grid_->linear(c);
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const std::uint32_t j = sorted_[k];
      if (j == i) continue;
      const Vec<D> xij = xi - points_[j];
      if (xij.squaredNorm() < r2) out.push_back(j);
    }
  };
  std::array<int, D> c;
  if constexpr (D == 2) {
    for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
      for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) scan_cell(c);
  } else {
    for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2])
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0]) scan_cell(c);
  }
}

template class CellListSearch<2>;
template class CellListSearch<3>;
template std::pair<Vec<2>, Vec<2>> bounding_box(std::span<const Vec<2>>, double);
template std::pair<Vec<3>, Vec<3>> bounding_box(std::span<const Vec<3>>, double);

}  // namespace sph::engine
