#pragma once
// The once-per-pair loop over a cluster pair list (cluster_list.hpp), for a term whose two halves
// are known together (an attraction: f_ji follows from f_ij). For each cluster ci and each
// partner cj ≥ ci, cj's 8 positions and masses are loaded as whole batches, once for all of ci's
// members; each member i then evaluates the frame (x_ij, r², the support test, 1/|x_ij| by the
// square root and division of pair_loop.hpp) and the term against all 8 at once. The term
// returns {to i, to j}; i's parts are summed lane by lane over its partners in list order and
// added once, j's parts are summed over ci's members in member order and added to cj's 8
// contiguous fixed-point sums with one vector add a coordinate. Within ci itself only the pairs
// with j after i in the cluster count, so each pair is evaluated once.
//
// Every sum is either in a fixed order (i's lanes, j's over ci's members) or in fixed point (the
// sums over clusters), so the result is the same whatever the split of the clusters between
// threads. Collect the sums (FixedPointSum::total, slot by slot) after every range has run.
// sum_cluster_pairs runs the same frames for a scalar total (an energy, a pair count).
#include <array>
#include <span>
#include <utility>

#include "batch_vec.hpp"
#include "cluster_list.hpp"
#include "fixed_point_sum.hpp"
#include "pair_loop.hpp"
#include "parallel.hpp"

namespace sph::engine {

// One member i of cluster ci against the 8 slots of cj.
template <int D>
struct ClusterPairs {
  BatchVec<D> xij;  // x_i − x_j
  Batch r2;         // |x_ij|²
  Batch r, inverse_r;  // |x_ij| and 1/|x_ij|, with |x_ij| floored at 1e-9 of the support
  BatchMask inside;    // slots holding a pair within the support (and counted here)
  Batch mass_j;
  double mass_i = 0.0;
};

// The frames of cluster ci against each of its partners cj: for each member a of ci with a pair
// in the support, visit(a, cj, p); then partner_done(cj) once ci's members are through with cj.
template <int D, class Visit, class PartnerDone>
[[gnu::always_inline]] inline void cluster_frames(std::size_t ci, const ClusterList& list,
                                                  std::span<const ClusterRecord<D>> records, double support,
                                                  Visit&& visit, PartnerDone&& partner_done) {
  const double support2 = support * support, floor2 = 1e-18 * support2;
  const Batch lane([](auto l) { return static_cast<double>(l); });
  const ClusterRecord<D>& own = records[ci];
  const std::size_t members = list.count[ci];
  for (const std::uint32_t cj : list.partners(ci)) {
    const ClusterRecord<D>& other = records[cj];
    BatchVec<D> xj;
    for (int d = 0; d < D; ++d) xj[d].copy_from(other[static_cast<std::size_t>(d)].data(), stdx::element_aligned);
    const Batch mass_j(other[D].data(), stdx::element_aligned);
    const BatchMask real = lane < static_cast<double>(list.count[cj]);
    const auto frame = [&](std::size_t a) {
      ClusterPairs<D> p;
      for (int d = 0; d < D; ++d) p.xij[d] = own[static_cast<std::size_t>(d)][a] - xj[d];
      p.r2 = p.xij.squaredNorm();
      p.inside = real && p.r2 < support2;
      if (cj == ci) p.inside = p.inside && lane > static_cast<double>(a);
      set_distance(p, floor2);
      p.mass_j = mass_j, p.mass_i = own[D][a];
      return p;
    };
    // Two members at a time: two independent chains (r², the square root, the division, the
    // kernel) side by side in the instruction stream, which one frame's latency leaves idle
    // (the cohesion −7%; four at a time spill and take twice as long).
    std::size_t a = 0;
    for (; a + 1 < members; a += 2) {
      const ClusterPairs<D> p0 = frame(a), p1 = frame(a + 1);
      if (stdx::any_of(p0.inside)) visit(a, cj, p0);
      if (stdx::any_of(p1.inside)) visit(a + 1, cj, p1);
    }
    if (a < members) {
      const ClusterPairs<D> p0 = frame(a);
      if (stdx::any_of(p0.inside)) visit(a, cj, p0);
    }
    partner_done(cj);
  }
}

template <int D, class Term>
[[gnu::flatten]] inline void exchange_cluster_pairs(IndexRange clusters, const ClusterList& list,
                                                    std::span<const ClusterRecord<D>> records, double support,
                                                    Term&& term, FixedPointSum<D>& sums) {
  constexpr std::size_t width = ClusterList::width;
  auto& part = sums.local();
  for (std::size_t ci = clusters.begin; ci < clusters.end; ++ci) {
    std::array<BatchVec<D>, width> to_i{};
    BatchVec<D> to_j{};
    cluster_frames<D>(
        ci, list, records, support,
        [&](std::size_t a, std::uint32_t, const ClusterPairs<D>& p) {
          const auto [part_i, part_j] = term(p);
          accumulate(to_i[a], p.inside, part_i);
          accumulate(to_j, p.inside, part_j);
        },
        [&](std::uint32_t cj) {
          sums.add_lanes(part, cj * width, to_j);
          to_j = BatchVec<D>{};
        });
    for (std::size_t a = 0; a < list.count[ci]; ++a) sums.add(part, ci * width + a, lane_sum(to_i[a]));
  }
}

// Σ term(p) over every pair within the support, each once (a Batch a frame; for the analyzers:
// an energy, a pair count). Each cluster's sum runs in list order and the clusters' sums are
// added by reduce_blocks, so the total is the same on every thread count.
template <int D, class Term>
[[gnu::flatten]] inline double sum_cluster_pairs(const ClusterList& list, std::span<const ClusterRecord<D>> records,
                                                 double support, Term&& term) {
  return reduce_blocks(list.clusters(), 0.0, [&](IndexRange clusters) {
    double total = 0.0;
    for (std::size_t ci = clusters.begin; ci < clusters.end; ++ci) {
      Batch sum(0.0);
      cluster_frames<D>(
          ci, list, records, support,
          [&](std::size_t, std::uint32_t, const ClusterPairs<D>& p) { accumulate(sum, p.inside, term(p)); },
          [](std::uint32_t) {});
      total += lane_sum(sum);
    }
    return total;
  }, [](double a, double b) { return a + b; });
}

}  // namespace sph::engine
