#include "diagnostics.hpp"

#include <cstring>

#include <Eigen/Cholesky>

#include "cluster_loop.hpp"
#include "kernels/cubic_spline.hpp"
#include "pair_loop.hpp"
#include "parallel.hpp"
#include "stages/equation_of_state.hpp"

namespace sph::engine {

namespace {
template <int D, class Body>
double sum_over(std::size_t n, Body&& body) {
  return reduce_blocks(n, 0.0, [&](IndexRange r) {
    double s = 0.0;
    for (std::size_t i = r.begin; i < r.end; ++i) s += body(i);
    return s;
  }, [](double a, double b) { return a + b; });
}

template <int D, class Body>
Vec<D> vector_sum_over(std::size_t n, Body&& body) {
  return reduce_blocks(n, Vec<D>(Vec<D>::Zero()), [&](IndexRange r) {
    Vec<D> s = Vec<D>::Zero();
    for (std::size_t i = r.begin; i < r.end; ++i) s += body(i);
    return s;
  }, [](const Vec<D>& a, const Vec<D>& b) { return Vec<D>(a + b); });
}
// The cluster records of the current positions (the step's own may predate its drift).
template <int D>
AlignedVector<ClusterRecord<D>> current_cluster_records(const Simulation<D>& sim) {
  AlignedVector<ClusterRecord<D>> records(sim.clusters().clusters());
  for_blocks(records.size(), block_clusters, [&](IndexRange r) {
    pack_cluster_records<D>(r, sim.clusters(), sim.particles().position, sim.particles().mass, records);
  });
  return records;
}
}  // namespace

template <int D>
Energy energy(const Simulation<D>& sim) {
  const auto& p = sim.particles();
  const Model& m = sim.model();
  const Tait eos(m.rho0, m.c0, m.gamma);
  const std::size_t n = p.size();
  auto fluid = [&](std::size_t i) { return p.kind[i] == Kind::Fluid; };
  Energy e;
  e.kinetic = sum_over<D>(n, [&](std::size_t i) {
    return fluid(i) ? 0.5 * p.mass[i] * p.velocity[i].squaredNorm() : 0.0;
  });
  const bool clipped = m.tait_tension == TaitTension::Clipped;
  e.internal = sum_over<D>(n, [&](std::size_t i) {
    if (!fluid(i)) return 0.0;
    return p.mass[i] * (clipped ? eos.compression_energy(p.density[i]) : eos.internal_energy(p.density[i]));
  });
  e.wall_internal = sum_over<D>(n, [&](std::size_t i) {
    return p.kind[i] == Kind::Wall ? p.mass[i] * eos.internal_energy(p.density[i]) : 0.0;
  });
  e.gravity = sum_over<D>(n, [&](std::size_t i) {
    return fluid(i) ? p.mass[i] * m.gravity * p.position[i][D - 1] : 0.0;
  });
  if (m.cohesion) {  // −k Σ_i m_i Σ_j m_j W̃_ij, each pair counted twice
    const kernels::CubicSpline<D> W(m.tension_h);
    e.cohesion = -2.0 * m.cohesion_k *
                 sum_cluster_pairs<D>(sim.clusters(), current_cluster_records(sim), W.support(),
                                      [&](const ClusterPairs<D>& q) { return Batch(q.mass_i) * q.mass_j * W.W(q.r); });
  }
  return e;
}

template <int D>
VelocityNoise velocity_noise(const Simulation<D>& sim) {
  const auto& p = sim.particles();
  const kernels::CubicSpline<D> W(0.5 * sim.model().narrow_support());
  const double h = W.h;
  const std::span<const Vec<D>> x(p.position);
  const std::span<const Vec<D>> v(p.velocity);
  auto fluid = [&](std::size_t i) { return p.kind[i] == Kind::Fluid; };
  // The fit's moments in one vector: Σw, Σw d, Σw d dᵀ, Σw v, Σw v dᵀ, d = (x_j − x_i)/h; the
  // mean is Σw v / Σw.
  constexpr int first_moment = 1, second_moment = first_moment + D, velocity = second_moment + D * D,
                velocity_moment = velocity + D, moments = velocity_moment + D * D;
  using Fit = Eigen::Matrix<double, D + 1, D + 1>;
  using Rhs = Eigen::Matrix<double, D + 1, D>;
  return reduce_blocks(p.size(), VelocityNoise{}, [&](IndexRange range) {
    VelocityNoise noise;
    gather_pairs<D>(
        range, sim.neighbours(), Segment::FluidNear, W.support(), x, fluid,
        [&](const Pairs<D>& pairs) {
          const Batch w = pairs.gather(p.mass) * W.W(pairs.r);
          const BatchVec<D> d = Batch(-1.0 / h) * pairs.xij;
          const BatchVec<D> vj = pairs.gather(v);
          BatchVec<moments> m;
          m[0] = w;
          for (int a = 0; a < D; ++a) {
            const Batch wd = w * d[a];
            m[first_moment + a] = wd;
            for (int b = 0; b < D; ++b) m[second_moment + a * D + b] = wd * d[b];
            const Batch wv = w * vj[a];
            m[velocity + a] = wv;
            for (int b = 0; b < D; ++b) m[velocity_moment + a * D + b] = wv * d[b];
          }
          return m;
        },
        [&](std::size_t i, const Vec<moments>& m) {
          if (!fluid(i)) return;
          const double self = p.mass[i] * W.W(0.0);  // i, at d = 0, is part of its own mean and fit
          Fit A;
          Rhs B;
          A(0, 0) = m[0] + self;
          B.row(0) = (m.template segment<D>(velocity) + self * p.velocity[i]).transpose();
          for (int a = 0; a < D; ++a) {
            A(0, 1 + a) = A(1 + a, 0) = m[first_moment + a];
            for (int b = 0; b < D; ++b) A(1 + a, 1 + b) = m[second_moment + a * D + b];
            for (int c = 0; c < D; ++c) B(1 + a, c) = m[velocity_moment + c * D + a];
          }
          const Vec<D> mean = B.row(0).transpose() / A(0, 0);
          const Eigen::LDLT<Fit> solver(A);
          const Vec<D> fit =
              solver.info() == Eigen::Success && solver.rcond() > 1e-6 ? Vec<D>(solver.solve(B).row(0).transpose()) : mean;
          noise.about_mean += 0.5 * p.mass[i] * (p.velocity[i] - mean).squaredNorm();
          noise.beyond_linear += 0.5 * p.mass[i] * (p.velocity[i] - fit).squaredNorm();
        });
    return noise;
  }, [](const VelocityNoise& a, const VelocityNoise& b) {
    return VelocityNoise{a.about_mean + b.about_mean, a.beyond_linear + b.beyond_linear};
  });
}

template <int D>
double clumped_fraction(const Simulation<D>& sim) {
  const auto& p = sim.particles();
  const double half_dx = 0.5 * sim.model().dx;
  auto fluid = [&](std::size_t i) { return p.kind[i] == Kind::Fluid; };
  const double clumped = reduce_blocks(p.size(), 0.0, [&](IndexRange range) {
    double count = 0.0;
    gather_pairs<D>(  // the number of partners closer than dx/2
        range, sim.neighbours(), Segment::FluidNear, half_dx, std::span<const Vec<D>>(p.position), fluid,
        [](const Pairs<D>&) { return Batch(1.0); },
        [&](std::size_t i, double close) { count += fluid(i) && close > 0; });
    return count;
  }, [](double a, double b) { return a + b; });
  const double fluid_count = sum_over<D>(p.size(), [&](std::size_t i) { return fluid(i) ? 1.0 : 0.0; });
  return fluid_count > 0 ? clumped / fluid_count : 0.0;
}

template <int D>
double tension_fraction(const Simulation<D>& sim) {
  const auto& p = sim.particles();
  const double tension = sum_over<D>(p.size(), [&](std::size_t i) {
    return p.kind[i] == Kind::Fluid && p.pressure[i] < 0.0 ? 1.0 : 0.0;
  });
  const double fluid = sum_over<D>(p.size(), [&](std::size_t i) { return p.kind[i] == Kind::Fluid ? 1.0 : 0.0; });
  return fluid > 0 ? tension / fluid : 0.0;
}

template <int D>
Vec<D> fluid_momentum(const Particles<D>& p) {
  return vector_sum_over<D>(p.size(), [&](std::size_t i) -> Vec<D> {
    return p.kind[i] == Kind::Fluid ? Vec<D>(p.mass[i] * p.velocity[i]) : Vec<D>(Vec<D>::Zero());
  });
}

template <int D>
double fluid_mass(const Particles<D>& p) {
  return sum_over<D>(p.size(), [&](std::size_t i) { return p.kind[i] == Kind::Fluid ? p.mass[i] : 0.0; });
}

template <int D>
Vec<D> fluid_centre_of_mass(const Particles<D>& p) {
  const Vec<D> moment = vector_sum_over<D>(p.size(), [&](std::size_t i) -> Vec<D> {
    return p.kind[i] == Kind::Fluid ? Vec<D>(p.mass[i] * p.position[i]) : Vec<D>(Vec<D>::Zero());
  });
  return moment / fluid_mass(p);
}

template <int D>
std::uint64_t checksum(const Particles<D>& p) {
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = i;
  std::uint64_t hash = 14695981039346656037ull;
  auto mix = [&](const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t b = 0; b < bytes; ++b) hash = (hash ^ c[b]) * 1099511628211ull;
  };
  for (std::size_t i : by_id) {
    mix(p.position[i].data(), sizeof(double) * D);
    mix(p.velocity[i].data(), sizeof(double) * D);
    mix(&p.density[i], sizeof(double));
  }
  return hash;
}

template <int D>
double fluid_pairs_within(const Simulation<D>& sim, Segment segment, double support) {
  const auto& p = sim.particles();
  auto fluid = [&](std::size_t i) { return p.kind[i] == Kind::Fluid; };
  return reduce_blocks(p.size(), 0.0, [&](IndexRange range) {
    double count = 0.0;
    gather_pairs<D>(range, sim.neighbours(), segment, support, std::span<const Vec<D>>(p.position), fluid,
                    [](const Pairs<D>&) { return Batch(1.0); }, [&](std::size_t, double c) { count += c; });
    return count;
  }, [](double a, double b) { return a + b; });
}

template <int D>
double cohesion_pairs(const Simulation<D>& sim) {
  if (!sim.model().cohesion) return 0.0;
  return 2.0 * sum_cluster_pairs<D>(sim.clusters(), current_cluster_records(sim), sim.model().wide_support(),
                                    [](const ClusterPairs<D>&) { return Batch(1.0); });
}

template <int D>
double nearest_fluid_pair2(const Simulation<D>& sim) {
  const auto& p = sim.particles();
  auto fluid = [&](std::size_t i) { return p.kind[i] == Kind::Fluid; };
  // Every entry: none has moved out further than the list radius plus the skin since the build.
  const double list_radius = sim.model().narrow_support() + 2.0 * sim.model().skin;
  return reduce_blocks(p.size(), std::numeric_limits<double>::infinity(), [&](IndexRange range) {
    double nearest = std::numeric_limits<double>::infinity();
    gather_pairs<D>(range, sim.neighbours(), Segment::FluidNear, list_radius, std::span<const Vec<D>>(p.position),
                    fluid, [](const Pairs<D>& pairs) { return Smallest{pairs.r2}; },
                    [&](std::size_t, double r2) { nearest = std::min(nearest, r2); });
    return nearest;
  }, [](double a, double b) { return std::min(a, b); });
}

#define SPH_INSTANTIATE(D)                                       \
  template Energy energy<D>(const Simulation<D>&);               \
  template VelocityNoise velocity_noise<D>(const Simulation<D>&); \
  template double clumped_fraction<D>(const Simulation<D>&);     \
  template double fluid_pairs_within<D>(const Simulation<D>&, Segment, double); \
  template double cohesion_pairs<D>(const Simulation<D>&);       \
  template double nearest_fluid_pair2<D>(const Simulation<D>&);  \
  template double tension_fraction<D>(const Simulation<D>&);     \
  template Vec<D> fluid_momentum<D>(const Particles<D>&);        \
  template Vec<D> fluid_centre_of_mass<D>(const Particles<D>&);  \
  template double fluid_mass<D>(const Particles<D>&);            \
  template std::uint64_t checksum<D>(const Particles<D>&);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)

}  // namespace sph::engine
