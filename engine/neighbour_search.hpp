#pragma once
// The neighbour-search interface. Two implementations: a cell list over the (sorted) particles,
// the fast path, and nanoflann's KD-tree, the reference it is tested against. Either one feeds
// the neighbour list builder; both are called once per particle at a rebuild, never per pair.
//
// A query may ask for fluid points only or for the others only (`Among`): a wall row needs only
// its fluid partners, and a fluid row its fluid partners out to the wide radius but its wall
// partners only within the narrow one, so the builder never scans wall points it would discard
// (in a drop impact the wall holds most of the particles).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "particles.hpp"
#include "vec.hpp"

namespace sph::engine {

struct Neighbour {
  // Left uninitialised by default: a query sizes its output for every candidate it scans before
  // it writes the ones it keeps (engine/cell_list.cpp), and zeroing them would cost what it saves.
  Neighbour() {}  // not "= default", which resize would zero
  Neighbour(std::uint32_t j, double d2) : index(j), distance2(d2) {}
  std::uint32_t index;
  double distance2;  // |x_i − x_j|², as the search computed it
};
// The record kernels::store_kept writes.
static_assert(sizeof(Neighbour) == 16 && offsetof(Neighbour, index) == 0 && offsetof(Neighbour, distance2) == 8);

enum class Among { All, Fluid, NotFluid };  // which points a query returns, by their kind

template <int D>
class NeighbourSearch {
 public:
  virtual ~NeighbourSearch() = default;
  // Indexes the points and, if given, their kinds (a query among one kind needs them); later
  // queries use radii up to `max_radius`.
  void build(std::span<const Vec<D>> points, double max_radius, std::span<const Kind> kind = {}) {
    kinds_known_ = !kind.empty();
    do_build(points, max_radius, kind);
  }
  // Appends to `out` every j != i among `among` with |x_i - x_j| < radius (strictly), with its
  // squared distance, in an order fixed by the points alone: the points a query among the fluid
  // and one among the others return are those of a query among all, each in the same order.
  // Coincident points are neighbours (distance 0 < radius).
  void neighbours(std::size_t i, double radius, std::vector<Neighbour>& out, Among among = Among::All) const {
    if (among != Among::All && !kinds_known_)
      throw std::logic_error("a neighbour query among one kind of point on a search built without kinds");
    do_neighbours(i, radius, among, out);
  }

 private:
  bool kinds_known_ = false;
  virtual void do_build(std::span<const Vec<D>> points, double max_radius, std::span<const Kind> kind) = 0;
  virtual void do_neighbours(std::size_t i, double radius, Among among, std::vector<Neighbour>& out) const = 0;
};

enum class SearchKind { CellList, KdTree };

template <int D>
std::unique_ptr<NeighbourSearch<D>> make_search(SearchKind kind);

}  // namespace sph::engine
