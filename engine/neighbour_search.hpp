#pragma once
// The neighbour-search interface. Two implementations: a cell list over the (sorted) particles,
// the fast path, and nanoflann's KD-tree, the reference it is tested against. Either one feeds
// the neighbour list builder; both are called once per particle at a rebuild, never per pair.
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "vec.hpp"

namespace sph::engine {

struct Neighbour {
  std::uint32_t index;
  double distance2;  // |x_i − x_j|², as the search computed it
};

template <int D>
class NeighbourSearch {
 public:
  virtual ~NeighbourSearch() = default;
  // Indexes the points; later queries use radii up to `max_radius`.
  virtual void build(std::span<const Vec<D>> points, double max_radius) = 0;
  // Appends to `out` every j != i with |x_i - x_j| < radius (strictly), with its squared distance,
  // in an order fixed by the points alone. Coincident points are neighbours (distance 0 < radius).
  virtual void neighbours(std::size_t i, double radius, std::vector<Neighbour>& out) const = 0;
};

enum class SearchKind { CellList, KdTree };

template <int D>
std::unique_ptr<NeighbourSearch<D>> make_search(SearchKind kind);

}  // namespace sph::engine
