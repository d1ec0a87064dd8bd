#pragma once
// The one neighbour loop every pairwise stage on the neighbour list runs on (the once-per-pair
// cohesion runs on the cluster list instead: cluster_loop.hpp). It gathers into particle i only
// (no atomics, no write to j), so the result does not depend on how the range was split between
// threads. It takes i's neighbour-list
// segment in batches of 8 (kernels/simd.hpp): x_j gathered (or read with j's other fields from
// PositionMass or PairState records, one load a lane; a term may read a second record, such as
// PairMotion, the same way), r² and the support test lane by lane,
// |x_ij| by the vector square root and 1/|x_ij| by one division (both correctly rounded), and the term
// evaluated once for the whole batch. Lane l sums the entries l, l+8, l+16, … and the lanes are
// added in a fixed order at the end, so the sum is the same on every instruction set and thread
// count. Two batches are built before either term runs (`Together`), which lets their chains
// overlap; they are still summed in entry order.
//
// A pair term is a small callable (const Pairs<D>&) -> contribution, written for batches: it
// reads j's fields through `p.gather`, holds no loop, and returns its contribution to i (a Batch,
// a BatchVec<D> or a std::tuple of them; a Smallest for a minimum instead of a sum). Lanes outside
// the support are masked out here, not in the term. `finish(i, sum)` stores the result (a double,
// a Vec<D> or a tuple of them).
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>

#include "batch_vec.hpp"
#include "neighbour_list.hpp"

namespace sph::engine {

// A particle's position and mass in one 32-byte record (x_0 … x_{D−1}, m, zero padding in 2D): a
// loop over these reads each lane's x_j and m_j with one load instead of D + 1 gathers
// (kernels/simd.hpp, gather_records). For the stages that need no other field of j (the density
// drift); pack_position_mass writes them once the step's positions are final.
using PositionMass = std::array<double, 4>;

template <int D>
void pack_position_mass(IndexRange range, std::span<const Vec<D>> position, std::span<const double> mass,
                        std::span<PositionMass> out) {
  for (std::size_t i = range.begin; i < range.end; ++i) {
    PositionMass record{};
    for (int d = 0; d < D; ++d) record[static_cast<std::size_t>(d)] = position[i][d];
    record[D] = mass[i];
    out[i] = record;
  }
}

// x, the volume, the density δ-SPH diffuses, m, ρ and p/ρ² in one 64-byte record (x_0 … x_{D−1},
// V = m/ρ, ρ − ρ̄ or ρ, m, ρ, p/ρ², zero padding in 2D): j's fields in the loops of the density
// gradient and the wall forces, packed once the step's pressures are known; their batches read
// them with one load a lane. V_j packed is a division a particle instead of one a pair. The
// density gradient's fields come first: in 2D they are the record's first four, which its loop
// reads alone (half the loads' width and half the transposes: the 2D stage −7%).
using PairState = std::array<double, 8>;

// The place of each field in a PairState record.
template <int D>
struct PairStateField {
  static constexpr std::size_t volume = D, diffused_density = D + 1, mass = D + 2, density = D + 3,
                               pressure_over_density2 = D + 4;
};

// `density_mean` empty: δ-SPH diffuses ρ itself.
template <int D>
void pack_pair_state(IndexRange range, std::span<const Vec<D>> position, std::span<const double> mass,
                     std::span<const double> density, std::span<const double> pressure_over_density2,
                     std::span<const double> density_mean, std::span<PairState> out) {
  using F = PairStateField<D>;
  for (std::size_t i = range.begin; i < range.end; ++i) {
    PairState record{};
    for (int d = 0; d < D; ++d) record[static_cast<std::size_t>(d)] = position[i][d];
    record[F::volume] = mass[i] / density[i];
    record[F::diffused_density] = density_mean.empty() ? density[i] : density[i] - density_mean[i];
    record[F::mass] = mass[i], record[F::density] = density[i];
    record[F::pressure_over_density2] = pressure_over_density2[i];
    out[i] = record;
  }
}

// v in one 32-byte record (v_0 … v_{D−1}, zero padding): j's velocity in Verlet's continuity over
// the wall pairs (stages/continuity.hpp), beside its PairState, read with one load a lane instead
// of D gathers.
template <int D>
using PairMotion = std::array<double, 4>;

template <int D>
void pack_pair_motion(IndexRange range, std::span<const Vec<D>> velocity, std::span<PairMotion<D>> out) {
  static_assert(D <= 4);
  for (std::size_t i = range.begin; i < range.end; ++i) {
    PairMotion<D> record{};
    for (int d = 0; d < D; ++d) record[static_cast<std::size_t>(d)] = velocity[i][d];
    out[i] = record;
  }
}

// One batch of i's neighbours.
template <int D>
struct Pairs {
  std::size_t i = 0;
  std::size_t entry = 0;  // the list entry of lane 0; lane l is entry + l
  std::array<std::uint32_t, batch_lanes> j{};  // lanes past the segment's end repeat its last entry
  BatchVec<D> xij;  // x_i − x_j
  Batch r2;         // |x_ij|²
  Batch r, inverse_r;  // |x_ij| and 1/|x_ij|, with |x_ij| floored at 1e-9 of the support
  BatchMask inside;  // lanes holding a pair within the support
  bool full = false;  // all 8 lanes hold entries of the segment
  Batch mass_j;       // m_j: set only in a loop over PositionMass or PairState records
  Batch density_j, pressure_over_density2_j;  // ρ_j and p_j/ρ_j²: set only in a loop over PairState records
  Batch diffused_density_j;  // what δ-SPH diffuses (ρ_j or ρ_j − ρ̄_j): the same
  Batch volume_j;            // V_j = m_j/ρ_j: the same

  Batch gather(std::span<const double> field) const { return kernels::gather(field.data(), j.data(), 1); }
  // j's fields from a second set of records (PairMotion): one load a lane, transposed.
  template <std::size_t N>
  std::array<Batch, N> gather(std::span<const std::array<double, N>> records) const {
    return kernels::gather_records(records.data(), j.data());
  }
  BatchVec<D> gather(std::span<const Vec<D>> field) const {
    BatchVec<D> v;
    for (int d = 0; d < D; ++d) v[d] = kernels::gather(field.data()->data() + d, j.data(), D);
    return v;
  }
  // Per-pair state, one value per list entry: read and written for the lanes inside only.
  // A full batch reads and writes its 8 entries whole and blends (a masked store is slow here).
  Batch load(std::span<const double> per_entry) const {
    Batch v(0.0);
    if (full) v.copy_from(per_entry.data() + entry, stdx::element_aligned);
    else stdx::where(inside, v).copy_from(per_entry.data() + entry, stdx::element_aligned);
    return v;
  }
  void store(std::span<double> per_entry, const Batch& v) const {
    if (full) {
      Batch kept(per_entry.data() + entry, stdx::element_aligned);
      stdx::where(inside, kept) = v;
      kept.copy_to(per_entry.data() + entry, stdx::element_aligned);
    } else {
      stdx::where(inside, v).copy_to(per_entry.data() + entry, stdx::element_aligned);
    }
  }
};

// A frame's |x_ij| and 1/|x_ij| from its r², floored at floor2 (coincident particles): the vector
// square root and one division, both correctly rounded, so every instruction set gives the same
// bits. They replaced a Newton reciprocal square root (a bit-trick guess, four dependent steps),
// which cut each pair stage's time by 20–37% (perf/RESULTS.md). `p` is Pairs here, ClusterPairs
// in cluster_loop.hpp.
template <class Frame>
inline void set_distance(Frame& p, double floor2) {
  p.r = kernels::square_root(kernels::larger(p.r2, Batch(floor2)));
  p.inverse_r = 1.0 / p.r;
}

// acc += c in the lanes of `mask`.
inline void accumulate(Batch& acc, const BatchMask& mask, const Batch& c) { kernels::masked_add(acc, mask, c); }
template <int D>
inline void accumulate(BatchVec<D>& acc, const BatchMask& mask, const BatchVec<D>& c) {
  for (int d = 0; d < D; ++d) accumulate(acc[d], mask, c[d]);
}
template <class... Parts>
inline void accumulate(std::tuple<Parts...>& acc, const BatchMask& mask, const std::tuple<Parts...>& c) {
  [&]<std::size_t... n>(std::index_sequence<n...>) {
    (accumulate(std::get<n>(acc), mask, std::get<n>(c)), ...);
  }(std::index_sequence_for<Parts...>{});
}

// A contribution combined by minimum instead of sum (the nearest partner, say); +∞ where none.
struct Smallest {
  Batch value = Batch(std::numeric_limits<double>::infinity());
};
inline void accumulate(Smallest& acc, const BatchMask& mask, const Smallest& c) {
  kernels::masked_min(acc.value, mask, c.value);
}

// A contribution counted into `Bins` bins (a radial distribution, say): the term sets `bin`, each
// lane's bin index; indices outside [0, Bins) are not counted. The accumulator's `count` holds
// the counts, and i's value is that array.
template <std::size_t Bins>
struct Histogram {
  Batch bin = Batch(-1.0);
  std::array<double, Bins> count{};
};
template <std::size_t Bins>
inline void accumulate(Histogram<Bins>& acc, const BatchMask& mask, const Histogram<Bins>& c) {
  for (std::size_t l = 0; l < batch_lanes; ++l) {
    const double b = c.bin[l];
    if (mask[l] && b >= 0.0 && b < static_cast<double>(Bins)) acc.count[static_cast<std::size_t>(b)] += 1.0;
  }
}

// A batch accumulator's value for i: the sum of its lanes, their minimum for a Smallest, the
// counts of a Histogram, each part's for a tuple.
template <class Sum>
inline auto reduce_lanes(const Sum& acc) {
  return lane_sum(acc);
}
inline double reduce_lanes(const Smallest& acc) { return stdx::hmin(acc.value); }
template <std::size_t Bins>
inline const std::array<double, Bins>& reduce_lanes(const Histogram<Bins>& acc) {
  return acc.count;
}
template <class... Parts>
inline auto reduce_lanes(const std::tuple<Parts...>& acc) {
  return std::apply([](const auto&... part) { return std::tuple{reduce_lanes(part)...}; }, acc);
}

// The loop, over positions (gathered coordinate by coordinate) or PositionMass or PairState
// records (one load a lane, j's other fields with them; a loop over PairState records that reads
// only the leading fields x, V and the diffused density, `StateFields` = D + 2, loads only those
// where they fit in four). flatten: the term and the SIMD library's helpers are inlined into the
// loop, so a batch stays in registers.
template <int D, int Together, std::size_t StateFields, class Positions, class Active, class Term, class Finish>
[[gnu::flatten]] inline void pair_batches(IndexRange range, const NeighbourList& list, Segment segment, double support,
                                          Positions x, Active&& active, Term&& term, Finish&& finish) {
  constexpr bool with_state = std::is_same_v<Positions, std::span<const PairState>>;
  constexpr bool records = with_state || std::is_same_v<Positions, std::span<const PositionMass>>;
  using F = PairStateField<D>;
  static_assert(StateFields == F::diffused_density + 1 || StateFields == std::tuple_size_v<PairState>,
                "a PairState loop reads the leading fields (x, V, the diffused density) or all of them");
  constexpr bool leading_four = with_state && StateFields <= 4;
  static_assert(Together == 1 || Together == 2, "batches are taken one or two at a time");
  using Contribution = std::invoke_result_t<Term&, const Pairs<D>&>;
  const double support2 = support * support, floor2 = 1e-18 * support2;
  const Batch lane([](auto l) { return static_cast<double>(l); });
  for (std::size_t i = range.begin; i < range.end; ++i) {
    Contribution acc{};
    if (active(i)) {
      BatchVec<D> xi;
      for (int d = 0; d < D; ++d) xi[d] = Batch(x[i][static_cast<std::size_t>(d)]);
      const auto neighbours = list.of(i, segment);
      const std::size_t first = static_cast<std::size_t>(neighbours.data() - list.index.data());
      // The batch of entries k … k + 7: j, x_ij, r², the support test, |x_ij| and 1/|x_ij|.
      const auto frame = [&](std::size_t k) {
        Pairs<D> p;  // one batch's lifetime, so that it can live in registers
        p.i = i;
        const std::size_t count = std::min<std::size_t>(batch_lanes, neighbours.size() - k);
        p.entry = first + k;
        p.full = count == batch_lanes;
        if (p.full)
          std::copy_n(neighbours.data() + k, batch_lanes, p.j.data());
        else
          for (std::size_t l = 0; l < batch_lanes; ++l) p.j[l] = neighbours[k + std::min(l, count - 1)];
        if constexpr (leading_four) {
          const auto fields = kernels::gather_first_four(x.data(), p.j.data());
          for (int d = 0; d < D; ++d) p.xij[d] = xi[d] - fields[static_cast<std::size_t>(d)];
          p.volume_j = fields[F::volume], p.diffused_density_j = fields[F::diffused_density];
        } else if constexpr (with_state) {
          const auto fields = kernels::gather_records(x.data(), p.j.data());
          for (int d = 0; d < D; ++d) p.xij[d] = xi[d] - fields[static_cast<std::size_t>(d)];
          p.volume_j = fields[F::volume], p.diffused_density_j = fields[F::diffused_density];
          p.mass_j = fields[F::mass], p.density_j = fields[F::density];
          p.pressure_over_density2_j = fields[F::pressure_over_density2];
        } else if constexpr (records) {
          const auto fields = kernels::gather_records(x.data(), p.j.data());
          for (int d = 0; d < D; ++d) p.xij[d] = xi[d] - fields[static_cast<std::size_t>(d)];
          p.mass_j = fields[D];
        } else {
          p.xij = xi - p.gather(x);
        }
        p.r2 = p.xij.squaredNorm();
        p.inside = lane < static_cast<double>(count) && p.r2 < support2;
        set_distance(p, floor2);
        return p;
      };
      // Two batches at a time where `Together` is 2, as in cluster_loop.hpp: two independent
      // chains side by side (the 2D impact's density gradient and fluid forces −10%); the sum
      // still takes them in entry order, so the bits are those of one at a time.
      std::size_t k = 0;
      if constexpr (Together == 2)
        for (; k + batch_lanes < neighbours.size(); k += 2 * batch_lanes) {
          const Pairs<D> p0 = frame(k), p1 = frame(k + batch_lanes);
          if (stdx::any_of(p0.inside)) accumulate(acc, p0.inside, term(p0));
          if (stdx::any_of(p1.inside)) accumulate(acc, p1.inside, term(p1));
        }
      for (; k < neighbours.size(); k += batch_lanes) {
        const Pairs<D> p0 = frame(k);
        if (stdx::any_of(p0.inside)) accumulate(acc, p0.inside, term(p0));
      }
    }
    finish(i, reduce_lanes(acc));
  }
}

template <int D, int Together = 2, class Active, class Term, class Finish>
inline void gather_pairs(IndexRange range, const NeighbourList& list, Segment segment, double support,
                         std::span<const Vec<D>> x, Active&& active, Term&& term, Finish&& finish) {
  pair_batches<D, Together, std::tuple_size_v<PairState>>(range, list, segment, support, x, active, term, finish);
}
template <int D, int Together = 2, class Active, class Term, class Finish>
inline void gather_pairs(IndexRange range, const NeighbourList& list, Segment segment, double support,
                         std::span<const PositionMass> x, Active&& active, Term&& term, Finish&& finish) {
  pair_batches<D, Together, std::tuple_size_v<PairState>>(range, list, segment, support, x, active, term, finish);
}
// `StateFields`: how many of the record's leading fields the term reads (PairStateField).
template <int D, int Together = 2, std::size_t StateFields = std::tuple_size_v<PairState>, class Active, class Term,
          class Finish>
inline void gather_pairs(IndexRange range, const NeighbourList& list, Segment segment, double support,
                         std::span<const PairState> x, Active&& active, Term&& term, Finish&& finish) {
  pair_batches<D, Together, StateFields>(range, list, segment, support, x, active, term, finish);
}

// dW(r)/r, the factor that turns x_ij into ∇_i W_ij. Coincident particles (r = 0, x_ij = 0)
// get a finite factor (r is floored) times a zero vector, hence no force, instead of 0/0.
// `p` is a batch's frame: Pairs here, ClusterPairs in cluster_loop.hpp.
template <class Kernel, class Frame>
inline Batch gradient_factor(const Kernel& W, const Frame& p) {
  return W.dW(p.r) * p.inverse_r;
}

inline constexpr auto every_particle = [](std::size_t) { return true; };

}  // namespace sph::engine
