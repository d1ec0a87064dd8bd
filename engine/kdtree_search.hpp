#pragma once
// nanoflann's KD-tree behind the NeighbourSearch interface. nanoflann stays inside
// kdtree_search.cpp: its 1.4 → 1.5 API change (SearchParams renamed) touches one file.
#include <memory>

#include "neighbour_search.hpp"

namespace sph::engine {

template <int D>
class KdTreeSearch final : public NeighbourSearch<D> {
 public:
  KdTreeSearch();
  ~KdTreeSearch() override;
 private:
  void do_build(std::span<const Vec<D>> points, double max_radius, std::span<const Kind> kind) override;
  void do_neighbours(std::size_t i, double radius, Among among, std::vector<Neighbour>& out) const override;

  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::span<const Kind> kind_;
};

extern template class KdTreeSearch<2>;
extern template class KdTreeSearch<3>;

}  // namespace sph::engine
