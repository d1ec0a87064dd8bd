#pragma once
// The pairwise attraction a_i = 2k Σ_j m_j ∇_i W_ij over one neighbour segment: the law shared
// by cohesion (fluid partners, W̃ with h̃) and adhesion (wall partners, W with h).
#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"

namespace sph::engine {

template <int D, class Kernel>
void attraction(IndexRange range, const NeighbourList& list, Segment partners, const Kernel& W,
                double k, std::span<const Kind> kind, std::span<const Vec<D>> position,
                std::span<const double> mass, std::span<Vec<D>> acceleration) {
  gather_pairs<D>(
      range, list, partners, W.support(), position,
      [&](std::size_t i) { return kind[i] == Kind::Fluid; },
      [&](const Pairs<D>& p) { return cohesion_term(p.gather(mass), k, gradient_factor(W, p)) * p.xij; },
      [&](std::size_t i, const Vec<D>& a) { acceleration[i] = a; });
}

}  // namespace sph::engine
