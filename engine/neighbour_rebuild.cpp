#include "neighbour_rebuild.hpp"

#include "cell_grid.hpp"
#include "cell_list.hpp"
#include "parallel.hpp"

namespace sph::engine {

template <int D>
NeighbourRebuild<D>::NeighbourRebuild(const RebuildPolicy& policy)
    : policy_(policy), search_(make_search<D>(policy.search)) {}

template <int D>
NeighbourRebuild<D>::~NeighbourRebuild() = default;

template <int D>
double NeighbourRebuild<D>::max_displacement2(const Particles<D>& p) const {
  return reduce_blocks(
      p.size(), 0.0,
      [&](IndexRange r) {
        double m = 0.0;
        for (std::size_t i = r.begin; i < r.end; ++i)
          m = std::max(m, (p.position[i] - built_at_[i]).squaredNorm());
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
}

template <int D>
bool NeighbourRebuild<D>::update(Particles<D>& p, NeighbourList& list, bool force) {
  const double half_skin = 0.5 * policy_.skin;
  if (!force && built_at_.size() == p.size() && policy_.skin > 0 &&
      max_displacement2(p) < half_skin * half_skin)
    return false;

  const double narrow = policy_.narrow_support + policy_.skin;
  const double wide = policy_.wide_support > 0 ? policy_.wide_support + policy_.skin : 0.0;
  const double radius = std::max(narrow, wide);

  const auto [lo, hi] = bounding_box<D>(p.position, radius);
  const CellGrid<D> grid(lo, hi, radius);
  spatial_order<D>(grid, p.position, p.id, keys_, order_);
  p.permute(order_, spare_);

  search_->build(p.position, radius, p.kind);
  build_neighbour_list<D>(*search_, p.position, p.kind, narrow, wide, list, workspace_);
  built_at_ = p.position;
  ++rebuilds_;
  return true;
}

template class NeighbourRebuild<2>;
template class NeighbourRebuild<3>;

}  // namespace sph::engine
