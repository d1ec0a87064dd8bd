#pragma once
// The one neighbour loop every pairwise stage runs on. It gathers into particle i only (no
// atomics, no write to j), in the fixed order of i's neighbour-list segment, so the result does
// not depend on how the range was split between threads.
//
// A pair term is a small callable (acc, i, j, x_ij, r²) -> void that adds one pair's
// contribution to the accumulator; it holds no loop. A term that also takes the list entry's
// index (acc, i, j, x_ij, r², entry) can keep per-pair state. `finish(i, acc)` stores the result.
#include <span>
#include <type_traits>

#include "neighbour_list.hpp"

namespace sph::engine {

// A zero accumulator: Eigen vectors are not zeroed by value-initialisation.
template <class T>
inline T zero_of() {
  if constexpr (requires { T::Zero(); }) return T::Zero();
  else return T{};
}

template <class Accumulator, int D, class Active, class Term, class Finish>
inline void gather_pairs(IndexRange range, const NeighbourList& list, Segment segment,
                         double support, std::span<const Vec<D>> x, Active&& active, Term&& term,
                         Finish&& finish) {
  const double support2 = support * support;
  for (std::size_t i = range.begin; i < range.end; ++i) {
    Accumulator acc = zero_of<Accumulator>();
    if (active(i)) {
      const Vec<D> xi = x[i];
      const auto neighbours = list.of(i, segment);
      const std::size_t first = static_cast<std::size_t>(neighbours.data() - list.index.data());
      for (std::size_t k = 0; k < neighbours.size(); ++k) {
        const std::uint32_t j = neighbours[k];
        const Vec<D> xij = xi - x[j];
        const double r2 = xij.squaredNorm();
        if (r2 >= support2) continue;
        if constexpr (std::is_invocable_v<Term&, Accumulator&, std::size_t, std::uint32_t, const Vec<D>&, double,
                                          std::size_t>)
          term(acc, i, j, xij, r2, first + k);
        else
          term(acc, i, j, xij, r2);
      }
    }
    finish(i, acc);
  }
}

// dW(r)/r, the factor that turns x_ij into ∇_i W_ij. Coincident particles (r = 0, x_ij = 0)
// get a finite factor times a zero vector, hence no force, instead of 0/0.
template <class Kernel>
inline double gradient_factor(const Kernel& W, double r2) {
  const double r = std::sqrt(r2);
  return W.dW(r) / std::max(r, 1e-9 * W.h);
}

inline constexpr auto every_particle = [](std::size_t) { return true; };

}  // namespace sph::engine
