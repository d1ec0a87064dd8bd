// Fixed-point sums (engine/fixed_point_sum.hpp): the same terms added in any order, split over
// any number of parts, give the same bits, and the result is the exact sum to within one
// resolution step per term (each term is rounded once, to bound · 2^-62 or finer).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/fixed_point_sum.hpp"

using namespace sph::engine;

TEST_CASE("fixed-point sum: order and split do not change the bits, error within a resolution step a term") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 5, terms = 4000;
  std::vector<std::size_t> target(terms);
  std::vector<Vec<3>> value(terms);
  for (std::size_t t = 0; t < terms; ++t) target[t] = t % n, value[t] = Vec<3>(u(rng), 1e-6 * u(rng), 1e3 * u(rng));
  const double bound = 1e3 * terms;  // |term| ≤ 1e3, |partial sum| ≤ 1e3 · terms

  auto sum_in = [&](const std::vector<std::size_t>& order, std::size_t parts) {
    FixedPointSum<3> sums;
    sums.reset(n, bound);
    std::vector<FixedPointSum<3>::Part> split(parts);
    for (auto& part : split)
      for (auto& coordinate : part) coordinate.assign(n, 0);
    for (std::size_t k = 0; k < order.size(); ++k) sums.add(split[k % parts], target[order[k]], value[order[k]]);
    // Gather the parts into this thread's own, as total does across threads.
    auto& mine = sums.local();
    for (const auto& part : split)
      for (std::size_t d = 0; d < 3; ++d)
        for (std::size_t i = 0; i < n; ++i) mine[d][i] += part[d][i];
    std::vector<Vec<3>> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = sums.total(i);
    return std::pair{out, sums.resolution()};
  };
  std::vector<std::size_t> order(terms);
  std::iota(order.begin(), order.end(), 0);
  const auto [forward, resolution] = sum_in(order, 1);
  std::shuffle(order.begin(), order.end(), rng);
  const auto [shuffled, unused] = sum_in(order, 7);
  for (std::size_t i = 0; i < n; ++i) CHECK(forward[i] == shuffled[i]);  // bitwise

  CHECK(resolution <= bound * 0x1p-61);
  CHECK(resolution > bound * 0x1p-63);
  // The reference in long double (64-bit mantissa: its own error, ~1e-15 here, is far below the
  // allowance of one resolution step, 1e-12, per term).
  std::vector<std::array<long double, 3>> exact(n, {0.0L, 0.0L, 0.0L});
  for (std::size_t t = 0; t < terms; ++t)
    for (int d = 0; d < 3; ++d) exact[target[t]][d] += value[t][d];
  const double per_particle = static_cast<double>(terms / n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d)
      CHECK(std::abs(static_cast<long double>(forward[i][d]) - exact[i][d]) <= per_particle * resolution);
}

TEST_CASE("fixed-point sum: a bound that is negative or not finite is refused, a zero one keeps the scale finite") {
  FixedPointSum<2> sums;
  CHECK_THROWS_AS(sums.reset(3, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(sums.reset(3, std::numeric_limits<double>::infinity()), std::invalid_argument);
  CHECK_THROWS_AS(sums.reset(3, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  // A bound of zero (every term zero: a fluid at rest has no viscous term) is raised to 2^-900.
  sums.reset(3, 0.0);
  CHECK(sums.resolution() == 0x1p-961);
  auto& part = sums.local();
  sums.add(part, 1, Vec<2>(0.0, 0x1p-901));
  CHECK(sums.total(1) == Vec<2>(0.0, 0x1p-901));
}
