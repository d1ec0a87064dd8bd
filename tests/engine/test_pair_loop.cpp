// The batched neighbour loop (engine/pair_loop.hpp): on a hand-made list whose segments are not
// multiples of the batch width, every pair inside the support counts once and nothing else does
// (padding lanes, entries past the support), tuples of sums come back component by component,
// and per-entry state is read and written only for the pairs inside the support.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/pair_loop.hpp"

using namespace sph::engine;

namespace {
// Particle 0 sees particles 1..n (segment FluidNear), at distances 0.1, 0.2, …; particle 1 sees 0.
struct Setup {
  std::vector<Vec<2>> x;
  NeighbourList list;
  explicit Setup(std::uint32_t n) {
    x.push_back(Vec<2>::Zero());
    for (std::uint32_t k = 1; k <= n; ++k) x.push_back(Vec<2>(0.1 * k, 0.0));
    list.rows.resize(x.size());
    list.rows[0] = {0, 0, n, n};
    for (std::uint32_t k = 1; k <= n; ++k) list.index.push_back(k);
    list.index.push_back(0);
    list.rows[1] = {n, n, n + 1, n + 1};
    for (std::size_t k = 2; k < x.size(); ++k) list.rows[k] = {n + 1, n + 1, n + 1, n + 1};
  }
};
}  // namespace

TEST_CASE("pair loop: 13 neighbours, support 1.05: the 10 inside count once each, padding never") {
  Setup s(13);
  std::vector<double> count(s.x.size()), sum_r2(s.x.size());
  std::vector<Vec<2>> sum_x(s.x.size());
  gather_pairs<2>(
      IndexRange{0, s.x.size()}, s.list, Segment::FluidNear, 1.05, std::span<const Vec<2>>(s.x), every_particle,
      [](const Pairs<2>& p) { return std::tuple{Batch(1.0), p.r2, p.xij}; },
      [&](std::size_t i, const std::tuple<double, double, Vec<2>>& t) {
        count[i] = std::get<0>(t), sum_r2[i] = std::get<1>(t), sum_x[i] = std::get<2>(t);
      });
  CHECK(count[0] == 10);  // 0.1 … 1.0 inside 1.05; 1.1, 1.2, 1.3 outside
  double expected_r2 = 0.0, expected_x = 0.0;
  for (int k = 1; k <= 10; ++k) expected_r2 += 0.01 * k * k, expected_x -= 0.1 * k;
  CHECK(sum_r2[0] == doctest::Approx(expected_r2).epsilon(1e-14));
  CHECK(sum_x[0][0] == doctest::Approx(expected_x).epsilon(1e-14));
  CHECK(sum_x[0][1] == 0.0);
  CHECK(count[1] == 1);  // particle 1's one neighbour, a batch of 1 and 7 padding lanes
  CHECK(sum_x[1][0] == doctest::Approx(0.1).epsilon(1e-15));
  for (std::size_t k = 2; k < s.x.size(); ++k) CHECK(count[k] == 0);
}

TEST_CASE("pair loop: per-entry state is stored for the pairs inside the support only") {
  Setup s(11);
  std::vector<double> per_entry(s.list.entries(), -1.0);
  gather_pairs<2>(
      IndexRange{0, 1}, s.list, Segment::FluidNear, 0.55, std::span<const Vec<2>>(s.x), every_particle,
      [&](const Pairs<2>& p) {
        const Batch before = p.load(per_entry);
        p.store(per_entry, p.r2);
        return before;
      },
      [&](std::size_t, double before) { CHECK(before == -5.0); });  // 5 pairs inside read −1 each
  for (std::size_t e = 0; e < per_entry.size(); ++e) {
    const double r = 0.1 * static_cast<double>(e + 1);
    if (e < 5) CHECK(per_entry[e] == doctest::Approx(r * r).epsilon(1e-14));
    else CHECK(per_entry[e] == -1.0);
  }
}

TEST_CASE("pair loop: |x_ij| is sqrt(r²) and 1/|x_ij| its reciprocal, correctly rounded, so every ISA agrees") {
  // Distances k · 0.1 · √2 · (1 + 1e-3 k), none a double, so an approximate square root (the
  // Newton one this replaced was within 1.5 ulp) misses the rounding in some lane; the floor
  // only for the coincident particle.
  std::vector<Vec<2>> x{Vec<2>::Zero()};
  for (int k = 1; k <= 11; ++k) x.emplace_back(0.1 * k * (1 + 1e-3 * k), 0.1 * k * (1 + 1e-3 * k));
  x.emplace_back(Vec<2>::Zero());  // coincident with particle 0
  NeighbourList list;
  list.rows.assign(x.size(), {12, 12, 12, 12});
  for (std::uint32_t k = 1; k <= 12; ++k) list.index.push_back(k);
  list.rows[0] = {0, 0, 12, 12};
  const double support = 2.0, support2 = support * support, floor2 = 1e-18 * support2;  // the loop's floor
  std::size_t checked = 0;
  gather_pairs<2>(
      IndexRange{0, 1}, list, Segment::FluidNear, support, std::span<const Vec<2>>(x), every_particle,
      [&](const Pairs<2>& p) {
        for (std::size_t l = 0; l < batch_lanes; ++l) {
          if (!p.inside[l]) continue;
          const double r = std::sqrt(std::max(p.r2[l], floor2));
          CHECK(p.r[l] == r);
          CHECK(p.inverse_r[l] == 1.0 / r);
          ++checked;
        }
        return Batch(0.0);
      },
      [](std::size_t, double) {});
  CHECK(checked == 12);
}

TEST_CASE("pair loop: a Smallest contribution gives the minimum over the pairs inside only, +inf where none") {
  Setup s(13);
  std::vector<double> nearest(s.x.size());
  gather_pairs<2>(
      IndexRange{0, s.x.size()}, s.list, Segment::FluidNear, 1.05, std::span<const Vec<2>>(s.x), every_particle,
      // −r²: the entries past the support (r = 1.1 … 1.3, and the padding that repeats r = 1.3)
      // would give a smaller value than any pair inside, so only the mask keeps them out.
      [](const Pairs<2>& p) { return Smallest{-p.r2}; },
      [&](std::size_t i, double m) { nearest[i] = m; });
  CHECK(nearest[0] == doctest::Approx(-1.0).epsilon(1e-15));
  CHECK(nearest[1] == doctest::Approx(-0.01).epsilon(1e-15));
  CHECK(nearest[2] == std::numeric_limits<double>::infinity());
}

TEST_CASE("pair loop: a Histogram counts the pairs inside by bin, beside a Smallest in a tuple") {
  Setup s(13);
  std::array<double, 4> bins{};
  double nearest = 0.0;
  gather_pairs<2>(
      IndexRange{0, 1}, s.list, Segment::FluidNear, 1.05, std::span<const Vec<2>>(s.x), every_particle,
      // Bins of width 0.25 in r: r = 0.1, 0.2 → 0; 0.3, 0.4 → 1; 0.5 … 0.7 → 2; 0.8, 0.9 → 3. r = 1.0,
      // inside the support, falls in bin 4, past the last; r past the support (1.1 … 1.3) is not counted.
      [](const Pairs<2>& p) {
        Histogram<4> h;
        h.bin = stdx::floor(p.r * 4.0 + 1e-9);
        return std::tuple{Smallest{p.r}, h};
      },
      [&](std::size_t, const std::tuple<double, std::array<double, 4>>& t) {
        nearest = std::get<0>(t), bins = std::get<1>(t);
      });
  CHECK(nearest == doctest::Approx(0.1).epsilon(1e-14));
  CHECK(bins[0] == 2);
  CHECK(bins[1] == 2);
  CHECK(bins[2] == 3);
  CHECK(bins[3] == 2);
}

TEST_CASE("pair loop: a term reads j's velocity from PairMotion records, lane by lane") {
  Setup s(13);
  const std::size_t n = s.x.size();
  std::vector<Vec<2>> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = Vec<2>(1.0 + k, -2.0 * k);
  std::vector<PairMotion<2>> motion(n);
  pack_pair_motion<2>({0, n}, v, motion);
  CHECK(motion[5] == PairMotion<2>{v[5][0], v[5][1], 0.0, 0.0});
  // Σ_j v_j over the 10 partners inside the support, from the records' batches.
  std::vector<Vec<2>> sum(n);
  gather_pairs<2>(
      IndexRange{0, n}, s.list, Segment::FluidNear, 1.05, std::span<const Vec<2>>(s.x), every_particle,
      [&](const Pairs<2>& p) {
        const auto fields = p.gather(std::span<const PairMotion<2>>(motion));
        BatchVec<2> c;
        for (int d = 0; d < 2; ++d) c[d] = fields[static_cast<std::size_t>(d)];
        return c;
      },
      [&](std::size_t i, const Vec<2>& total) { sum[i] = total; });
  Vec<2> expected = Vec<2>::Zero();
  for (std::size_t k = 1; k <= 10; ++k) expected += v[k];
  CHECK(sum[0][0] == doctest::Approx(expected[0]).epsilon(1e-14));
  CHECK(sum[0][1] == doctest::Approx(expected[1]).epsilon(1e-14));
  CHECK(sum[1] == v[0]);
}
