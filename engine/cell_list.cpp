#include "cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/simd.hpp"

namespace sph::engine {

template <int D>
std::pair<Vec<D>, Vec<D>> bounding_box(std::span<const Vec<D>> points, double pad) {
  if (points.empty()) return {Vec<D>::Constant(-pad), Vec<D>::Constant(pad)};
  Vec<D> lo = points[0], hi = points[0];
  for (const auto& x : points) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  return {lo.array() - pad, hi.array() + pad};
}

template <int D>
void CellListSearch<D>::do_build(std::span<const Vec<D>> points, double max_radius, std::span<const Kind> kind) {
  points_ = points;
  const auto [lo, hi] = bounding_box<D>(points, max_radius);
  grid_.emplace(lo, hi, 0.5 * max_radius);
  origin_ = lo;
  const std::size_t cells = grid_->cell_count();
  const auto fluid = [&](std::size_t i) { return kind.empty() || kind[i] == Kind::Fluid; };  // none given: one run
  // Counting sort on (fluid first, cell): count each cell's fluid points and its others.
  fluid_start_.assign(cells + 1, 0);
  others_start_.assign(cells + 1, 0);
  cell_of_.resize(points.size());
  rank_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cell_of_[i] = static_cast<std::uint32_t>(grid_->linear(grid_->cell_of(points[i])));
    ++(fluid(i) ? fluid_start_ : others_start_)[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) fluid_start_[c + 1] += fluid_start_[c];
  others_start_[0] = fluid_start_[cells];
  for (std::size_t c = 0; c < cells; ++c) others_start_[c + 1] += others_start_[c];
  // Padded by a batch: a query's batch reads the indices of all its lanes (cell_list.hpp).
  sorted_.assign(points.size() + kernels::batch_lanes, 0);
  fill_.resize(2 * cells);  // the next free slot of each cell's fluid run and of its others' run
  for (std::size_t c = 0; c < cells; ++c) fill_[2 * c] = fluid_start_[c], fill_[2 * c + 1] = others_start_[c];
  for (std::size_t i = 0; i < points.size(); ++i)
    sorted_[rank_[i] = fill_[2 * cell_of_[i] + !fluid(i)]++] = static_cast<std::uint32_t>(i);
  for (int d = 0; d < D; ++d) {
    auto& coordinate = sorted_coordinates_[static_cast<std::size_t>(d)];
    coordinate.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) coordinate[k] = points[sorted_[k]][d];
  }
}

template <int D>
void CellListSearch<D>::do_neighbours(std::size_t i, double radius, Among among, std::vector<Neighbour>& out) const {
  const Vec<D>& xi = points_[i];
  const double r2 = radius * radius, cell = grid_->cell_size();
  const int reach = static_cast<int>(std::ceil(radius / cell));
  const auto home = grid_->cell_of(xi);
  const auto& dims = grid_->dims();
  std::array<int, D> lo, hi;
  for (int d = 0; d < D; ++d) lo[d] = std::max(0, home[d] - reach), hi[d] = std::min(dims[d] - 1, home[d] + reach);

  // Squared distance from xi to the nearest point of cell c along axis d (0 inside its slab).
  auto gap2 = [&](int d, int c) {
    const double lower = origin_[d] + c * cell, upper = lower + cell;
    const double g = xi[d] < lower ? lower - xi[d] : (xi[d] > upper ? xi[d] - upper : 0.0);
    return g * g;
  };
  // |x_i − x_k|² summed over the coordinates in order, as Eigen's squaredNorm does.
  const kernels::Batch lane([](auto l) { return static_cast<double>(l); });
  // Room for every candidate of the strip and a batch more first, then each batch's kept lanes
  // stored at once (kernels::store_kept), the vector cut back to what was kept at the end: a
  // push_back a neighbour behind a branch on each kept lane took 2.4 times as long (perf/RESULTS.md).
  const double self = rank_[i];  // i's own place in sorted_, which a query leaves out
  auto scan = [&](std::uint32_t first, std::uint32_t last) {
    const std::size_t size = out.size();
    out.resize(size + (last - first) + kernels::batch_lanes);
    Neighbour* slot = out.data() + size;
    for (std::uint32_t k = first; k < last; k += kernels::batch_lanes) {
      const kernels::Batch place = lane + static_cast<double>(k);
      const kernels::BatchMask present = place < static_cast<double>(last);
      kernels::Batch d2(0.0);
      for (int d = 0; d < D; ++d) {
        kernels::Batch x(0.0);
        kernels::stdx::where(present, x).copy_from(sorted_coordinates_[static_cast<std::size_t>(d)].data() + k,
                                                   kernels::stdx::element_aligned);
        const kernels::Batch gap = xi[d] - x;
        d2 = d == 0 ? gap * gap : d2 + gap * gap;
      }
      slot += kernels::store_kept(present && d2 < r2 && place != self, sorted_.data() + k, d2, slot);
    }
    out.resize(static_cast<std::size_t>(slot - out.data()));
  };
  // The row of cells `c` (c[0] ignored) within reach g_row² across x: the cells along x whose slab
  // is within reach are consecutive, and so are their points of each kind.
  auto scan_row = [&](std::array<int, D> c, double g_row) {
    int a = lo[0], b = hi[0];
    while (a <= b && g_row + gap2(0, a) >= r2) ++a;
    while (b >= a && g_row + gap2(0, b) >= r2) --b;
    if (a > b) return;
    c[0] = a;
    const std::size_t first = grid_->linear(c), last = first + static_cast<std::size_t>(b - a) + 1;
    if (among != Among::NotFluid) scan(fluid_start_[first], fluid_start_[last]);
    if (among != Among::Fluid) scan(others_start_[first], others_start_[last]);
  };
  std::array<int, D> c{};
  if constexpr (D == 2) {
    for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1]) {
      const double g1 = gap2(1, c[1]);
      if (g1 < r2) scan_row(c, g1);
    }
  } else {
    for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
      const double g2 = gap2(2, c[2]);
      if (g2 >= r2) continue;
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1]) {
        const double g1 = g2 + gap2(1, c[1]);
        if (g1 < r2) scan_row(c, g1);
      }
    }
  }
}

template class CellListSearch<2>;
template class CellListSearch<3>;
template std::pair<Vec<2>, Vec<2>> bounding_box(std::span<const Vec<2>>, double);
template std::pair<Vec<3>, Vec<3>> bounding_box(std::span<const Vec<3>>, double);

}  // namespace sph::engine
