#include "kdtree_search.hpp"

#include <nanoflann.hpp>

#include "cell_list.hpp"

namespace sph::engine {

namespace {
template <int D>
struct PointCloud {
  std::span<const Vec<D>> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return points[i][d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
}  // namespace

template <int D>
struct KdTreeSearch<D>::Tree {
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud<D>>,
                                                    PointCloud<D>, D, std::uint32_t>;
  PointCloud<D> cloud;
  std::unique_ptr<Index> index;
};

template <int D>
KdTreeSearch<D>::KdTreeSearch() : tree_(std::make_unique<Tree>()) {}
template <int D>
KdTreeSearch<D>::~KdTreeSearch() = default;

template <int D>
void KdTreeSearch<D>::do_build(std::span<const Vec<D>> points, double, std::span<const Kind> kind) {
  tree_->cloud.points = points;
  kind_ = kind;
  tree_->index = std::make_unique<typename Tree::Index>(D, tree_->cloud,
                                                        nanoflann::KDTreeSingleIndexAdaptorParams(16));
}

template <int D>
void KdTreeSearch<D>::do_neighbours(std::size_t i, double radius, Among among, std::vector<Neighbour>& out) const {
  std::vector<std::pair<std::uint32_t, double>> found;
  const Vec<D>& xi = tree_->cloud.points[i];
  // nanoflann 1.4 with an L2 metric takes the *squared* radius, and keeps d² < radius².
  nanoflann::SearchParams params;
  params.sorted = false;
  tree_->index->radiusSearch(xi.data(), radius * radius, found, params);
  // The reference search filters by kind after the query.
  const auto wanted = [&](std::uint32_t j) {
    if (among == Among::All) return true;
    return (kind_[j] == Kind::Fluid) == (among == Among::Fluid);
  };
  for (const auto& [j, d2] : found)
    if (j != i && wanted(j)) out.push_back({j, d2});
}

template <int D>
std::unique_ptr<NeighbourSearch<D>> make_search(SearchKind kind) {
  if (kind == SearchKind::KdTree) return std::make_unique<KdTreeSearch<D>>();
  return std::make_unique<CellListSearch<D>>();
}

template class KdTreeSearch<2>;
template class KdTreeSearch<3>;
template std::unique_ptr<NeighbourSearch<2>> make_search(SearchKind);
template std::unique_ptr<NeighbourSearch<3>> make_search(SearchKind);

}  // namespace sph::engine
