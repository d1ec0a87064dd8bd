#pragma once
// Particle storage: a structure of arrays, sorted by cell. Every field is reached through
// `for_each_field`, so one permutation reorders all of them and none can go stale.
#include <cstdint>
#include <span>
#include <vector>

#include "vec.hpp"

namespace sph::engine {

enum class Kind : std::uint8_t {
  Fluid = 0,
  Wall = 1,     // fixed wall particle (dynamic boundary condition: carries density and pressure)
  Removed = 2,  // left the domain in a scene that removes escaped particles; takes no part
};

template <int D>
struct Particles {
  static constexpr int dimension = D;
  std::vector<std::uint32_t> id;  // creation index: stable under sorting, names particles in errors
  std::vector<Kind> kind;
  std::vector<double> mass;
  std::vector<Vec<D>> position;
  std::vector<Vec<D>> velocity;
  std::vector<Vec<D>> velocity_previous;  // v^{n-1}, for the Verlet (leapfrog over 2Δt) update
  std::vector<double> density;
  std::vector<double> density_previous;   // ρ^{n-1}
  std::vector<double> pressure;           // from the equation of state, each step
  std::vector<double> tension_density;    // ρ̃ = Σ m_j W̃_ij, where a scene needs it
  std::vector<double> density_mean;       // ρ̄, δ-SPH's running mean of ρ (Model::diffusion_memory)

  std::size_t size() const { return id.size(); }

  void add(Kind k, double m, const Vec<D>& x, const Vec<D>& v, double rho) {
    id.push_back(static_cast<std::uint32_t>(id.size()));
    kind.push_back(k);
    mass.push_back(m);
    position.push_back(x);
    velocity.push_back(v);
    velocity_previous.push_back(v);
    density.push_back(rho);
    density_previous.push_back(rho);
    pressure.push_back(0.0);
    tension_density.push_back(0.0);
    density_mean.push_back(rho);
  }

  // Calls f with the same field of each of `sets`: the one list of fields.
  template <class F, class... Sets>
  static void zip_fields(F&& f, Sets&... sets) {
    f(sets.id...), f(sets.kind...), f(sets.mass...), f(sets.position...), f(sets.velocity...),
        f(sets.velocity_previous...), f(sets.density...), f(sets.density_previous...), f(sets.pressure...),
        f(sets.tension_density...), f(sets.density_mean...);
  }
  template <class F>
  void for_each_field(F&& f) {
    zip_fields(f, *this);
  }
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<Particles&>(*this).for_each_field([&](const auto& field) { f(field); });
  }

  // Reorders every field so that new index n holds what old index order[n] held, writing
  // through `spare` (whose arrays keep their capacity from one call to the next: no allocation
  // once warm). The one-argument form uses a temporary spare.
  void permute(std::span<const std::uint32_t> order, Particles& spare);
  void permute(std::span<const std::uint32_t> order) {
    Particles spare;
    permute(order, spare);
  }

  std::size_t count(Kind k) const;
};

extern template struct Particles<2>;
extern template struct Particles<3>;

}  // namespace sph::engine
