#pragma once
// Stage: the neighbour rebuild. Sorts the particles along the Morton curve of their cells (one
// permutation for every field), indexes them, and builds the CSR list with radius
// (support + skin). Between rebuilds the list is reused: it stays complete while no particle
// has moved more than skin/2 since the last build (two particles closing in on each other
// close the gap by at most the sum of their displacements).
#include <memory>

#include "cell_grid.hpp"
#include "io/binary_stream.hpp"
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace sph::engine {

struct RebuildPolicy {
  double narrow_support;  // pressure kernel support (m)
  double wide_support;    // cohesion kernel support (m), 0 without cohesion
  double skin;            // m; 0 rebuilds every step
  SearchKind search;
};

template <int D>
class NeighbourRebuild {
 public:
  explicit NeighbourRebuild(const RebuildPolicy& policy);
  ~NeighbourRebuild();

  // Rebuilds when forced, when never built, or when the displacement check fails. Returns
  // whether it rebuilt (and so reordered `particles`).
  bool update(Particles<D>& particles, NeighbourList& list, bool force);

  std::size_t rebuilds() const { return rebuilds_; }
  void save(io::BinaryWriter& out) const { out.put(built_at_), out.put(rebuilds_); }
  void load(io::BinaryReader& in) { in.get(built_at_), in.get(rebuilds_); }
  const RebuildPolicy& policy() const { return policy_; }

 private:
  double max_displacement2(const Particles<D>& particles) const;

  RebuildPolicy policy_;
  std::unique_ptr<NeighbourSearch<D>> search_;
  std::vector<Vec<D>> built_at_;  // positions at the last build, in the sorted order
  std::size_t rebuilds_ = 0;
  // Kept between rebuilds so that a warm rebuild allocates nothing.
  std::vector<MortonKey> keys_;
  std::vector<std::uint32_t> order_;
  Particles<D> spare_;
  NeighbourListWorkspace workspace_;
};

extern template class NeighbourRebuild<2>;
extern template class NeighbourRebuild<3>;

}  // namespace sph::engine
