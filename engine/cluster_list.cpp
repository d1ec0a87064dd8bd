#include "cluster_list.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>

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
void build_cluster_list(std::span<const Vec<D>> x, std::span<const Kind> kind, double edge, double radius,
                        ClusterList& out, ClusterListWorkspace<D>& workspace) {
  constexpr std::size_t width = ClusterList::width;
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
  out.row.assign(clusters + 1, 0), out.partner.clear(), out.most_pairs = 0;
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
  auto& found = workspace.found;
  if (found.size() < blocks) found.resize(blocks);
  const double radius2 = radius * radius;
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    std::vector<std::uint32_t>& partners = found[b];
    partners.clear();
    for (std::size_t ci = b * clusters_per_block; ci < std::min(clusters, (b + 1) * clusters_per_block); ++ci) {
      const std::size_t first = partners.size();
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
          if (box_gap2<D>(box_lo[ci], box_hi[ci], box_lo[cj], box_hi[cj]) < radius2) partners.push_back(cj);
        }
      }
      std::sort(partners.begin() + static_cast<std::ptrdiff_t>(first), partners.end());
      out.row[ci + 1] = partners.size() - first;
    }
  });
  for (std::size_t c = 0; c < clusters; ++c) out.row[c + 1] += out.row[c];
  out.partner.reserve(out.row[clusters]);
  for (std::size_t b = 0; b < blocks; ++b) out.partner.insert(out.partner.end(), found[b].begin(), found[b].end());
  out.most_pairs = most_pairs(out, workspace.degree);
}

template <int D>
void select_cluster_partners(const ClusterList& wide, ClusterListWorkspace<D>& workspace, double radius,
                             ClusterList& out) {
  const std::size_t clusters = wide.clusters();
  out.member = wide.member, out.count = wide.count;
  out.row.assign(clusters + 1, 0), out.most_pairs = 0;
  const auto &box_lo = workspace.box_lo, &box_hi = workspace.box_hi;
  const double radius2 = radius * radius;
  const auto near = [&](std::size_t ci, std::uint32_t cj) {
    return box_gap2<D>(box_lo[ci], box_hi[ci], box_lo[cj], box_hi[cj]) < radius2;
  };
  const tbb::blocked_range<std::size_t> all(0, clusters, clusters_per_block);
  tbb::parallel_for(all, [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t ci = r.begin(); ci < r.end(); ++ci)
      for (const std::uint32_t cj : wide.partners(ci)) out.row[ci + 1] += near(ci, cj);
  });
  for (std::size_t c = 0; c < clusters; ++c) out.row[c + 1] += out.row[c];
  out.partner.resize(out.row[clusters]);
  tbb::parallel_for(all, [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t ci = r.begin(); ci < r.end(); ++ci) {
      std::uint64_t k = out.row[ci];
      for (const std::uint32_t cj : wide.partners(ci))
        if (near(ci, cj)) out.partner[k++] = cj;
    }
  });
  if (clusters > 0) out.most_pairs = most_pairs(out, workspace.degree);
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

template void build_cluster_list<2>(std::span<const Vec<2>>, std::span<const Kind>, double, double, ClusterList&,
                                    ClusterListWorkspace<2>&);
template void build_cluster_list<3>(std::span<const Vec<3>>, std::span<const Kind>, double, double, ClusterList&,
                                    ClusterListWorkspace<3>&);
template void select_cluster_partners<2>(const ClusterList&, ClusterListWorkspace<2>&, double, ClusterList&);
template void select_cluster_partners<3>(const ClusterList&, ClusterListWorkspace<3>&, double, ClusterList&);
template void pack_cluster_records<2>(IndexRange, const ClusterList&, std::span<const Vec<2>>, std::span<const double>,
                                      std::span<ClusterRecord<2>>);
template void pack_cluster_records<3>(IndexRange, const ClusterList&, std::span<const Vec<3>>, std::span<const double>,
                                      std::span<ClusterRecord<3>>);

}  // namespace sph::engine
