#pragma once
// Cluster pair list (GROMACS's scheme, Páll & Hess 2013) for the once-per-pair cohesion and the
// analyzers of its pairs (its energy, its pair count): the fluid particles grouped into clusters
// of up to 8 that are compact in space, and for each cluster ci the clusters cj ≥ ci whose
// bounding boxes come within the list radius. A pair loop
// over it (cluster_loop.hpp) loads a cluster's 8 positions and masses as whole batches and adds
// j's part to 8 contiguous sums, instead of gathering each j and scattering to it.
//
// Layout: columns of edge `edge` across the first D − 1 axes (Morton order of the columns),
// particles sorted along the last axis within a column and cut into runs of 8, a new cluster at
// each column's start. With edge = 8^(1/D) × the particle spacing a full cluster is about a
// cube of 2 × 2 × 2 spacings (3D) or a square of 2.8 × 2.8 (2D). Built from the positions of a
// neighbour rebuild, like the list, and valid as long as it: the radius includes the same skin.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "kernels/simd.hpp"
#include "particles.hpp"

namespace sph::engine {

struct ClusterList {
  static constexpr std::size_t width = kernels::batch_lanes;  // particles a cluster holds at most
  std::vector<std::uint32_t> member;  // per slot (cluster · width + lane): the particle; a slot past
                                      // a cluster's count repeats its first member
  std::vector<std::uint32_t> count;   // per cluster: its members, in its first slots
  std::vector<std::uint64_t> row;     // CSR over clusters: partners of ci in [row[ci], row[ci + 1])
  std::vector<std::uint32_t> partner;  // cj ≥ ci, ascending; ci itself first
  std::size_t most_pairs = 0;  // the most pairs a particle can be in: width × a cluster's most
                               // partners, counted both ways

  std::size_t clusters() const { return count.size(); }
  std::span<const std::uint32_t> partners(std::size_t ci) const {
    return {partner.data() + row[ci], partner.data() + row[ci + 1]};
  }
};

// What a build works in: kept from one build to the next, so a warm rebuild allocates nothing.
template <int D>
struct ClusterListWorkspace {
  struct ColumnKey {  // a particle's place: its column (Morton key), its last coordinate, its index
    std::uint64_t column;
    double height;
    std::uint32_t index;
    bool operator<(const ColumnKey& o) const {
      if (column != o.column) return column < o.column;
      if (height != o.height) return height < o.height;
      return index < o.index;  // keys are unique: the order is the same on every thread count
    }
  };
  std::vector<ColumnKey> keys;
  std::vector<Vec<D>> box_lo, box_hi, centre;  // per cluster
  std::vector<std::uint32_t> bucket_start, in_bucket, next;  // clusters binned by centre
  std::vector<std::vector<std::vector<std::uint32_t>>> found;  // partners, per list and block of clusters
  std::vector<std::size_t> degree;
};

// The clusters of the fluid particles of `x` and, for each of `radii` (the largest first, at most
// 4), their partners within it, into the list of the same index: one search, whose box tests
// serve every radius, and lists that share their clusters (member and count) and so their
// records (the cohesion's list and the pressure kernel's).
template <int D>
void build_cluster_lists(std::span<const Vec<D>> x, std::span<const Kind> kind, double edge,
                         std::span<const double> radii, std::span<ClusterList* const> lists,
                         ClusterListWorkspace<D>& workspace);
template <int D>
void build_cluster_list(std::span<const Vec<D>> x, std::span<const Kind> kind, double edge, double radius,
                        ClusterList& out, ClusterListWorkspace<D>& workspace) {
  ClusterList* const list = &out;
  build_cluster_lists<D>(x, kind, edge, std::span(&radius, 1), std::span(&list, 1), workspace);
}
template <int D>
void build_cluster_list(std::span<const Vec<D>> x, std::span<const Kind> kind, double edge, double radius,
                        ClusterList& out) {
  ClusterListWorkspace<D> workspace;
  build_cluster_list(x, kind, edge, radius, out, workspace);
}

// A cluster's positions and masses as batches (one 64-byte row each): x_0 … x_{D−1}, m, in the
// slot order of ClusterList; a slot past the count holds its first member's values. Packed once
// the step's positions are final.
template <int D>
using ClusterRecord = std::array<std::array<double, kernels::batch_lanes>, D + 1>;

template <int D>
void pack_cluster_records(IndexRange clusters, const ClusterList& list, std::span<const Vec<D>> position,
                          std::span<const double> mass, std::span<ClusterRecord<D>> out);

}  // namespace sph::engine
