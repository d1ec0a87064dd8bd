#include "cluster_list.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cell_grid.hpp"

namespace sph::engine {

namespace {
// Clusters a block of the partner search handles: each block's partners are found apart and
// laid out in block order, so the list does not depend on the thread count.
constexpr std::size_t clusters_per_block = 64;

// width × the most partners a cluster has, counted both ways: the most pairs a particle can be in.
std::size_t most_pairs(const ClusterList& list, std::vector<std::size_t>& degree) {
  degree.assign(list.clusters(), 0);
  for (std::size_t ci = 0; ci < list.clusters(); ++ci)
    for (const std::uint32_t cj : list.partners(ci)) ++degree[ci], degree[cj] += cj != ci;
  return ClusterList::width * *std::max_element(degree.begin(), degree.end());
}
}  // namespace

template <int D>
void build_cluster_lists(std::span<const Vec<D>> x, std::span<const Kind> kind, double edge,
                         std::span<const double> radii, std::span<ClusterList* const> lists,
                         ClusterListWorkspace<D>& workspace) {
  constexpr std::size_t width = ClusterList::width;
  if (radii.empty() || radii.size() > 4 || radii.size() != lists.size() || !std::is_sorted(radii.rbegin(), radii.rend()))
    throw std::invalid_argument("build_cluster_lists: one list a radius, 1 to 4 of them, the largest first");
  ClusterList& out = *lists[0];
  const double radius = radii[0];
  Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity());
  auto& keys = workspace.keys;
  keys.clear();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] == Kind::Fluid) lo = lo.cwiseMin(x[i]), keys.push_back({0, x[i][D - 1], static_cast<std::uint32_t>(i)});
  for (auto& key : keys) {
    typename CellGrid<D>::Cell column{};
    for (int d = 0; d + 1 < D; ++d) column[d] = static_cast<int>(std::floor((x[key.index][d] - lo[d]) / edge));
    key.column = CellGrid<D>::morton(column);
  }
  tbb::parallel_sort(keys.begin(), keys.end());

  // Runs of up to `width` along each column; slots past a cluster's count repeat its first member.
  out.member.clear(), out.count.clear();
  for (std::size_t n = 0; n < keys.size(); ++n) {
    if (n == 0 || out.count.back() == width || keys[n].column != keys[n - 1].column)
      out.count.push_back(0), out.member.resize(out.member.size() + width, keys[n].index);
    out.member[(out.count.size() - 1) * width + out.count.back()++] = keys[n].index;
  }
  const std::size_t clusters = out.count.size();

  // Bounding boxes, and a grid over their centres whose cells are wide enough that two boxes
  // within `radius` of each other have their centres in the same or adjacent cells.
  auto &box_lo = workspace.box_lo, &box_hi = workspace.box_hi, &centre = workspace.centre;
  box_lo.resize(clusters), box_hi.resize(clusters), centre.resize(clusters);
  double half_diagonal = 0.0;
  Vec<D> centre_lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), centre_hi = -centre_lo;
  for (std::size_t c = 0; c < clusters; ++c) {
    box_lo[c] = box_hi[c] = x[out.member[c * width]];
    for (std::size_t l = 1; l < out.count[c]; ++l)
      box_lo[c] = box_lo[c].cwiseMin(x[out.member[c * width + l]]), box_hi[c] = box_hi[c].cwiseMax(x[out.member[c * width + l]]);
    centre[c] = 0.5 * (box_lo[c] + box_hi[c]);
    half_diagonal = std::max(half_diagonal, 0.5 * (box_hi[c] - box_lo[c]).norm());
    centre_lo = centre_lo.cwiseMin(centre[c]), centre_hi = centre_hi.cwiseMax(centre[c]);
  }
  for (ClusterList* list : lists) {  // the others share the clusters
    if (list != &out) list->member = out.member, list->count = out.count;
    list->row.assign(clusters + 1, 0), list->partner.clear(), list->most_pairs = 0;
  }
  if (clusters == 0) return;
  const double cell = radius + 2.0 * half_diagonal;
  const CellGrid<D> grid(centre_lo, centre_lo + (centre_hi - centre_lo).cwiseMax(cell), cell);
  auto &bucket_start = workspace.bucket_start, &in_bucket = workspace.in_bucket, &next = workspace.next;
  bucket_start.assign(grid.cell_count() + 1, 0), in_bucket.resize(clusters);
  for (std::size_t c = 0; c < clusters; ++c) ++bucket_start[grid.linear(grid.cell_of(centre[c])) + 1];
  for (std::size_t b = 0; b < grid.cell_count(); ++b) bucket_start[b + 1] += bucket_start[b];
  next.assign(bucket_start.begin(), bucket_start.end() - 1);
  for (std::size_t c = 0; c < clusters; ++c) in_bucket[next[grid.linear(grid.cell_of(centre[c]))]++] = static_cast<std::uint32_t>(c);

  const std::size_t blocks = (clusters + clusters_per_block - 1) / clusters_per_block;
  auto& found = workspace.found;  // found[list][block]
  found.resize(lists.size());
  for (auto& per_block : found)
    if (per_block.size() < blocks) per_block.resize(blocks);
  std::array<double, 4> radius2{};
  for (std::size_t l = 0; l < radii.size(); ++l) radius2[l] = radii[l] * radii[l];
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    for (auto& per_block : found) per_block[b].clear();
    for (std::size_t ci = b * clusters_per_block; ci < std::min(clusters, (b + 1) * clusters_per_block); ++ci) {
      std::array<std::size_t, 4> first{};
      for (std::size_t l = 0; l < lists.size(); ++l) first[l] = found[l][b].size();
      const auto home = grid.cell_of(centre[ci]);
      for (int offset = 0; offset < (D == 2 ? 9 : 27); ++offset) {
        auto cell_index = home;
        bool inside = true;
        for (int d = 0, o = offset; d < D; ++d, o /= 3) {
          cell_index[d] += o % 3 - 1;
          inside = inside && cell_index[d] >= 0 && cell_index[d] < grid.dims()[d];
        }
        if (!inside) continue;
        const std::size_t bucket = grid.linear(cell_index);
        for (std::size_t k = bucket_start[bucket]; k < bucket_start[bucket + 1]; ++k) {
          const std::uint32_t cj = in_bucket[k];
          if (cj < ci) continue;
          const double gap2 = box_gap2<D>(box_lo[ci], box_hi[ci], box_lo[cj], box_hi[cj]);
          for (std::size_t l = 0; l < lists.size() && gap2 < radius2[l]; ++l) found[l][b].push_back(cj);
        }
      }
      for (std::size_t l = 0; l < lists.size(); ++l) {
        auto& partners = found[l][b];
        std::sort(partners.begin() + static_cast<std::ptrdiff_t>(first[l]), partners.end());
        lists[l]->row[ci + 1] = partners.size() - first[l];
      }
    }
  });
  for (std::size_t l = 0; l < lists.size(); ++l) {
    ClusterList& list = *lists[l];
    for (std::size_t c = 0; c < clusters; ++c) list.row[c + 1] += list.row[c];
    list.partner.clear();
    list.partner.reserve(list.row[clusters]);
    for (std::size_t b = 0; b < blocks; ++b) list.partner.insert(list.partner.end(), found[l][b].begin(), found[l][b].end());
    list.most_pairs = most_pairs(list, workspace.degree);
  }
}

template <int D>
void pack_cluster_records(IndexRange clusters, const ClusterList& list, std::span<const Vec<D>> position,
                          std::span<const double> mass, std::span<ClusterRecord<D>> out) {
  for (std::size_t c = clusters.begin; c < clusters.end; ++c)
    for (std::size_t l = 0; l < ClusterList::width; ++l) {
      const std::uint32_t p = list.member[c * ClusterList::width + l];
      for (int d = 0; d < D; ++d) out[c][static_cast<std::size_t>(d)][l] = position[p][d];
      out[c][D][l] = mass[p];
    }
}

template void build_cluster_lists<2>(std::span<const Vec<2>>, std::span<const Kind>, double, std::span<const double>,
                                     std::span<ClusterList* const>, ClusterListWorkspace<2>&);
template void build_cluster_lists<3>(std::span<const Vec<3>>, std::span<const Kind>, double, std::span<const double>,
                                     std::span<ClusterList* const>, ClusterListWorkspace<3>&);
template void pack_cluster_records<2>(IndexRange, const ClusterList&, std::span<const Vec<2>>, std::span<const double>,
                                      std::span<ClusterRecord<2>>);
template void pack_cluster_records<3>(IndexRange, const ClusterList&, std::span<const Vec<3>>, std::span<const double>,
                                      std::span<ClusterRecord<3>>);

}  // namespace sph::engine
