#pragma once
// Guards: the checks that turn a NaN, a particle leaving the domain or a collapsing time step
// into an error that names the stage, the step and the particle, instead of silent garbage.
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/particles.hpp"

namespace sph::engine {

inline constexpr std::size_t no_particle = std::numeric_limits<std::size_t>::max();

// A numerical failure: exit code 3 at the command line.
struct NumericalFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The lowest index in the range holding a non-finite value, or no_particle. `values` holds
// `width` doubles per particle (1 for scalars, D for vectors).
std::size_t first_non_finite(IndexRange range, std::span<const double> values, int width);

template <int D>
std::span<const double> as_doubles(std::span<const Vec<D>> v) {
  return {v.empty() ? nullptr : v.data()->data(), v.size() * D};
}

// The lowest index in the range of a fluid particle outside [lo, hi], or no_particle.
template <int D>
std::size_t first_outside(IndexRange range, std::span<const Kind> kind,
                          std::span<const Vec<D>> position, const double* lo, const double* hi);

}  // namespace sph::engine
