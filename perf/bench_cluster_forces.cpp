// Benchmark and prototype: the fluid-force loop's default terms (eq. 2's pressure sum form,
// Morris's viscosity, δ-SPH in Antuono's form, the nearest fluid partner) evaluated once per pair
// on a cluster pair list at the narrow radius (the frames of engine/cluster_loop.hpp, GROMACS's
// scheme), against the engine's stage fluid_forces on the neighbour list (each pair from both
// sides), on the same jittered lattice, one thread. It prints how far the two disagree and the
// median time of each; the cluster side's time includes packing its records. Then the same for
// the renormalised density gradient (compare_gradient, without --fixed-point).
//
// What an engine stage on clusters would add to this: fixed-point sums (engine/fixed_point_sum.hpp)
// with a bound for each sum, so that the threads' order does not matter (one thread adds here, in
// double, or with --fixed-point as the stage would), and the non-default forms (the tensile
// control, the Verlet rate, the artificial viscosity and stress). Results: perf/RESULTS.md, "The
// fluid forces once per pair on clusters, a prototype".
//
//   build/perf/bench_cluster_forces --dim 3 --side 46 --h-over-dx 2 [--drop] [--fixed-point]
#include <oneapi/tbb/global_control.h>
#include <spdlog/fmt/fmt.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/cluster_list.hpp"
#include "engine/cluster_loop.hpp"
#include "engine/fixed_point_sum.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/pair_loop.hpp"
#include "engine/pair_terms.hpp"
#include "engine/stages/density_gradient.hpp"
#include "engine/stages/fluid_forces.hpp"
#include "kernels/quintic_mod.hpp"

using namespace sph;
using namespace sph::engine;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A cluster's fields beyond x and m, as 8-lane rows in ClusterList slot order.
template <int D>
struct ClusterFields {
  enum Row { Density, PressureOverDensity2, Volume, Velocity, Gradient = Velocity + D, Rows = Gradient + D };
  std::array<std::array<double, batch_lanes>, Rows> row;
  Batch at(std::size_t r) const { return Batch(row[r].data(), stdx::element_aligned); }
};

// The sums of a cluster's members: acceleration, D_i / (2 δ h c0), nearest partner.
template <int D>
struct ClusterSums {
  BatchVec<D> acceleration;
  Batch diffusion = Batch(0.0);
  Batch nearest = Batch(std::numeric_limits<double>::infinity());
};

// The renormalised density gradient (stages/density_gradient.hpp) the same two ways: the engine's
// stage on the neighbour list, and once per pair on the clusters, Σ V_j (ρ_j − ρ_i) F x_ij and the
// lower triangle of L = −Σ V_j F x_ij x_ijᵀ, of which j takes V_i times what i takes per V_j
// (x_ji x_jiᵀ = x_ij x_ijᵀ, (ρ_i − ρ_j) x_ji = (ρ_j − ρ_i) x_ij); sums in double, one thread;
// each particle's L solved by Eigen's LDLT. Prints the agreement and the two times.
template <int D, class Kernel>
void compare_gradient(const Kernel& W, int reps, const NeighbourList& list, std::span<const PairState> state,
                      const ClusterList& clusters, std::span<const ClusterRecord<D>> records,
                      std::span<const ClusterFields<D>> fields) {
  using F = ClusterFields<D>;
  constexpr int G = D + D * (D + 1) / 2;  // the gradient's sum, then L's lower triangle
  const std::size_t n = state.size(), nc = clusters.clusters();
  const std::vector<Kind> kind(n, Kind::Fluid);
  std::vector<Vec<D>> engine_gradient(n), cluster_gradient(n);
  std::vector<double> t_list, t_cluster;
  for (int r = 0; r < reps; ++r)
    t_list.push_back(seconds([&] { density_gradient<D>({0, n}, list, W, kind, state, engine_gradient); }));
  std::vector<BatchVec<G>> sums(nc);
  for (int r = 0; r < reps; ++r)
    t_cluster.push_back(seconds([&] {
      std::fill(sums.begin(), sums.end(), BatchVec<G>{});
      for (std::size_t ci = 0; ci < nc; ++ci) {
        std::array<BatchVec<G>, batch_lanes> to_i{};
        BatchVec<G> to_j{};
        const F& own = fields[ci];
        cluster_frames<D>(
            ci, clusters, records, W.support(),
            [&](std::size_t a, std::uint32_t cj, const ClusterPairs<D>& p) {
              const F& other = fields[cj];
              const Batch Fij = gradient_factor(W, p), difference = other.at(F::Density) - own.row[F::Density][a];
              BatchVec<G> per_volume;
              for (int d = 0; d < D; ++d) per_volume[d] = difference * Fij * p.xij[d];
              int k = D;
              for (int column = 0; column < D; ++column)
                for (int row = column; row < D; ++row) per_volume[k++] = (-Fij * p.xij[column]) * p.xij[row];
              accumulate(to_i[a], p.inside, other.at(F::Volume) * per_volume);
              accumulate(to_j, p.inside, Batch(own.row[F::Volume][a]) * per_volume);
            },
            [&](std::uint32_t cj) {
              sums[cj] += to_j;
              to_j = BatchVec<G>{};
            });
        for (std::size_t a = 0; a < clusters.count[ci]; ++a)
          for (int k = 0; k < G; ++k) sums[ci][k][a] += lane_sum(to_i[a][k]);
      }
      for (std::size_t c = 0; c < nc; ++c)
        for (std::size_t l = 0; l < clusters.count[c]; ++l) {
          Vec<D> g;
          Eigen::Matrix<double, D, D> L;
          for (int d = 0; d < D; ++d) g[d] = sums[c][d][l];
          int k = D;
          for (int column = 0; column < D; ++column)
            for (int row = column; row < D; ++row) L(row, column) = L(column, row) = sums[c][k++][l];
          cluster_gradient[clusters.member[c * batch_lanes + l]] = L.ldlt().solve(g);
        }
    }));
  double largest = 0, difference = 0;
  for (std::size_t i = 0; i < n; ++i)
    largest = std::max(largest, engine_gradient[i].norm()),
    difference = std::max(difference, (engine_gradient[i] - cluster_gradient[i]).norm());
  fmt::print("density gradient: neighbour list {:.4g} s, clusters once per pair (double sums) {:.4g} s: ratio {:.2f}; "
             "agreement {:.1e} of the largest\n",
             median(t_list), median(t_cluster), median(t_list) / median(t_cluster), difference / largest);
}

template <int D>
void run(int side, double h_over_dx, int reps, bool drop, bool fixed_point) {
  constexpr double dx = 1e-4, nu = 1e-6;  // m, m²/s
  const double h = h_over_dx * dx, eta2 = 0.01 * h * h, skin = 0.3 * dx;
  // A jittered lattice (a cube of side³ points, or with `drop` the ball inscribed in it, whose
  // surface thins the particles' partners as a drop's does) with random ρ, p, v and ⟨∇ρ⟩
  // (of the order of an impact's).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec<D>> x, v, g;
  const double centre = 0.5 * (side - 1) * dx, ball2 = 0.25 * side * side * dx * dx;
  for (std::size_t k = 0; k < static_cast<std::size_t>(std::pow(side, D)); ++k) {
    Vec<D> p;
    std::size_t rest = k;
    for (int d = 0; d < D; ++d) p[d] = (static_cast<double>(rest % side) + 0.1 * u(rng)) * dx, rest /= side;
    if (!drop || (p - Vec<D>::Constant(centre)).squaredNorm() < ball2) x.push_back(p);
  }
  const std::size_t n = x.size();
  std::vector<Kind> kind(n, Kind::Fluid);
  std::vector<double> m(n), rho(n), pressure(n), pr2(n);
  for (std::size_t i = 0; i < n; ++i) {
    m[i] = 1000.0 * std::pow(dx, D) * (1.0 + 0.01 * u(rng)), rho[i] = 1000.0 * (1.0 + 0.01 * u(rng));
    pressure[i] = 100.0 * u(rng), pr2[i] = pressure[i] / (rho[i] * rho[i]);
    Vec<D> vi, gi;
    for (int d = 0; d < D; ++d) vi[d] = 0.1 * u(rng), gi[d] = 1e5 * u(rng);
    v.push_back(vi), g.push_back(gi);
  }
  const kernels::QuinticMod<D> W(h);
  const double support = W.support(), radius = support + skin;

  // The engine's stage on the neighbour list.
  CellListSearch<D> cells;
  cells.build(x, radius, kind);
  NeighbourList list;
  build_neighbour_list<D>(cells, x, kind, radius, 0.0, list);
  std::vector<PairState> state(n);
  std::vector<PairMotion<D>> motion(n);
  pack_pair_state<D>({0, n}, x, m, rho, pr2, {}, state);
  pack_pair_motion<D>({0, n}, v, g, motion);
  std::vector<Vec<D>> acceleration(n);
  std::vector<double> nearest(n), diffusion_rate(n);
  const DiffusionPart<D> diffusion{{0.1, h, 10.0, 1000.0, 9.81, eta2}, true, diffusion_rate};
  std::vector<double> t_list;
  for (int r = 0; r < reps; ++r)
    t_list.push_back(seconds([&] {
      fluid_forces<D>({0, n}, list, W, {nu, eta2}, {}, {}, kind, state, motion, pressure, {}, diffusion,
                      acceleration, nearest);
    }));

  // Once per pair on the cluster list: i's parts summed over its partners, j's over ci's
  // members, both added to the clusters' sums.
  ClusterList clusters;
  build_cluster_list<D>(x, kind, std::pow(8.0, 1.0 / D) * dx, radius, clusters);
  const std::size_t nc = clusters.clusters();
  std::vector<ClusterRecord<D>> records(nc);
  std::vector<ClusterFields<D>> fields(nc);
  std::vector<ClusterSums<D>> sums(nc);
  using F = ClusterFields<D>;
  // With `fixed_point`, the sums an engine stage needs so that the bits do not depend on the
  // threads' order: bounds on every term and partial sum from the fields' extremes (|dW| taken
  // at its largest over a fine sampling of r; F r²/(r² + η²) ≤ |dW|/(2η)).
  FixedPointSum<D> acceleration_sums;
  FixedPointSum<1> diffusion_sums;
  double largest_dW = 0;
  for (int k = 0; k <= 100000; ++k) largest_dW = std::max(largest_dW, std::abs(W.dW(support * k / 100000.0)));
  double heaviest = 0, largest_pr2 = 0, fastest = 0, steepest = 0, lightest_rho = rho[0], densest = rho[0];
  for (std::size_t i = 0; i < n; ++i)
    heaviest = std::max(heaviest, m[i]), largest_pr2 = std::max(largest_pr2, std::abs(pr2[i])),
    fastest = std::max(fastest, v[i].norm()), steepest = std::max(steepest, g[i].norm()),
    lightest_rho = std::min(lightest_rho, rho[i]), densest = std::max(densest, rho[i]);
  const double pairs_bound = static_cast<double>(std::max<std::size_t>(clusters.most_pairs, 1)),
               eta = std::sqrt(eta2), dW_bound = 1.01 * largest_dW;
  const double acceleration_bound =
      pairs_bound * heaviest * dW_bound * (2 * largest_pr2 + 4 * nu * 2 * fastest / (2 * lightest_rho) / (2 * eta));
  const double diffusion_bound = pairs_bound * heaviest / lightest_rho * dW_bound / (2 * eta) *
                                 ((densest - lightest_rho) + steepest * support);
  acceleration_sums.reset(nc * batch_lanes, acceleration_bound), diffusion_sums.reset(nc * batch_lanes, diffusion_bound);
  std::vector<double> t_cluster;
  for (int r = 0; r < reps; ++r)
    t_cluster.push_back(seconds([&] {
      pack_cluster_records<D>({0, nc}, clusters, x, m, records);
      for (std::size_t c = 0; c < nc; ++c) {
        for (std::size_t l = 0; l < batch_lanes; ++l) {
          const std::size_t i = clusters.member[c * batch_lanes + l];
          auto& row = fields[c].row;
          row[F::Density][l] = rho[i], row[F::PressureOverDensity2][l] = pr2[i], row[F::Volume][l] = m[i] / rho[i];
          for (int d = 0; d < D; ++d) row[F::Velocity + d][l] = v[i][d], row[F::Gradient + d][l] = g[i][d];
        }
        sums[c] = ClusterSums<D>{};
      }
      if (fixed_point)
        acceleration_sums.reset(nc * batch_lanes, acceleration_bound), diffusion_sums.reset(nc * batch_lanes, diffusion_bound);
      auto& acceleration_part = acceleration_sums.local();
      auto& diffusion_part = diffusion_sums.local();
      for (std::size_t ci = 0; ci < nc; ++ci) {
        std::array<ClusterSums<D>, batch_lanes> to_i{};
        ClusterSums<D> to_j{};
        const F& own = fields[ci];
        cluster_frames<D>(
            ci, clusters, records, support,
            [&](std::size_t a, std::uint32_t cj, const ClusterPairs<D>& p) {
              const F& other = fields[cj];
              const Batch Fij = gradient_factor(W, p);
              const double rho_i = own.row[F::Density][a];
              const Batch rho_j = other.at(F::Density);
              BatchVec<D> vij, gradient_sum;
              for (int d = 0; d < D; ++d)
                vij[d] = own.row[F::Velocity + d][a] - other.at(F::Velocity + d),
                gradient_sum[d] = own.row[F::Gradient + d][a] + other.at(F::Gradient + d);
              // Per unit partner mass: eq. 2's pressure and Morris's viscosity; i takes m_j times
              // it, j takes −m_i times it (x_ji = −x_ij, v_ji = −v_ij).
              BatchVec<D> per_mass =
                  pressure_term(Batch(1.0), own.row[F::PressureOverDensity2][a], other.at(F::PressureOverDensity2), Fij) * p.xij;
              per_mass += morris_viscosity_term(Batch(1.0), nu, Fij, p.r2, rho_i, rho_j, eta2) * vij;
              // δ-SPH (Antuono): ψ_ji = −ψ_ij, so j takes −V_i times what i takes per V_j.
              const Batch psi = (rho_j - rho_i) + 0.5 * gradient_sum.dot(p.xij);
              const Batch per_volume = -(psi * Fij * p.r2 * (1.0 / (p.r2 + eta2)));
              accumulate(to_i[a].acceleration, p.inside, p.mass_j * per_mass);
              accumulate(to_j.acceleration, p.inside, Batch(-p.mass_i) * per_mass);
              accumulate(to_i[a].diffusion, p.inside, other.at(F::Volume) * per_volume);
              accumulate(to_j.diffusion, p.inside, Batch(-own.row[F::Volume][a]) * per_volume);
              kernels::masked_min(to_i[a].nearest, p.inside, p.r);
              kernels::masked_min(to_j.nearest, p.inside, p.r);
            },
            [&](std::uint32_t cj) {
              if (fixed_point) {
                BatchVec<1> diffusion_j;
                diffusion_j[0] = to_j.diffusion;
                acceleration_sums.add_lanes(acceleration_part, cj * batch_lanes, to_j.acceleration);
                diffusion_sums.add_lanes(diffusion_part, cj * batch_lanes, diffusion_j);
              } else {
                sums[cj].acceleration += to_j.acceleration, sums[cj].diffusion += to_j.diffusion;
              }
              sums[cj].nearest = stdx::min(sums[cj].nearest, to_j.nearest);
              to_j = ClusterSums<D>{};
            });
        for (std::size_t a = 0; a < clusters.count[ci]; ++a) {
          if (fixed_point) {
            acceleration_sums.add(acceleration_part, ci * batch_lanes + a, lane_sum(to_i[a].acceleration));
            diffusion_sums.add(diffusion_part, ci * batch_lanes + a, Vec<1>(lane_sum(to_i[a].diffusion)));
          } else {
            for (int d = 0; d < D; ++d) sums[ci].acceleration[d][a] += lane_sum(to_i[a].acceleration[d]);
            sums[ci].diffusion[a] += lane_sum(to_i[a].diffusion);
          }
          sums[ci].nearest[a] = std::min(double(sums[ci].nearest[a]), stdx::hmin(to_i[a].nearest));
        }
      }
      if (fixed_point)
        for (std::size_t c = 0; c < nc; ++c)
          for (std::size_t l = 0; l < clusters.count[c]; ++l) {
            const Vec<D> a = acceleration_sums.total(c * batch_lanes + l);
            for (int d = 0; d < D; ++d) sums[c].acceleration[d][l] = a[d];
            sums[c].diffusion[l] = diffusion_sums.total(c * batch_lanes + l)[0];
          }
    }));

  // Agreement: the largest difference over the largest magnitude (acceleration, diffusion rate),
  // the largest difference of the nearest partner (m).
  double largest_a = 0, largest_d = 0, diff_a = 0, diff_d = 0, diff_nearest = 0;
  std::size_t inside = 0, slots = 0;
  for (std::size_t i = 0; i < n; ++i)
    largest_a = std::max(largest_a, acceleration[i].norm()), largest_d = std::max(largest_d, std::abs(diffusion_rate[i]));
  for (std::size_t c = 0; c < nc; ++c) {
    for (std::size_t l = 0; l < clusters.count[c]; ++l) {
      const std::size_t i = clusters.member[c * batch_lanes + l];
      Vec<D> a;
      for (int d = 0; d < D; ++d) a[d] = sums[c].acceleration[d][l];
      diff_a = std::max(diff_a, (a - acceleration[i]).norm());
      diff_d = std::max(diff_d, std::abs(diffusion.model.scale() * sums[c].diffusion[l] - diffusion_rate[i]));
      diff_nearest = std::max(diff_nearest, std::abs(sums[c].nearest[l] - nearest[i]));
    }
    // The lane slots of every member frame (each pair once) and those holding a pair in the support.
    for (const auto cj : clusters.partners(c))
      for (std::size_t a = 0; a < clusters.count[c]; ++a) {
        slots += batch_lanes;
        for (std::size_t l = (cj == c ? a + 1 : 0); l < clusters.count[cj]; ++l)
          inside += (x[clusters.member[c * batch_lanes + a]] - x[clusters.member[cj * batch_lanes + l]]).norm() < support;
      }
  }
  fmt::print("{}D {}, {} particles, h/dx = {}, 1 thread, medians of {}: neighbour list {:.4g} s ({} entries), "
             "clusters once per pair ({} sums) {:.4g} s ({:.1f}% of the lane slots in the support): ratio {:.2f}\n",
             D, drop ? "ball" : "cube", n, h_over_dx, reps, median(t_list), list.entries(),
             fixed_point ? "fixed-point" : "double", median(t_cluster),
             100.0 * inside / slots,
             median(t_list) / median(t_cluster));
  fmt::print("agreement: acceleration {:.1e}, diffusion rate {:.1e} of the largest; nearest partner {:.1e} m\n",
             diff_a / largest_a, diff_d / largest_d, diff_nearest);
  if (!fixed_point) compare_gradient<D>(W, reps, list, state, clusters, records, fields);  // its sums are double either way
}
}  // namespace

int main(int argc, char** argv) {
  int dim = 3, side = 46, reps = 7;
  double h_over_dx = 2.0;
  bool drop = false, fixed_point = false;
  for (int k = 1; k < argc; ++k) {
    const std::string key = argv[k];
    if (key == "--drop" || key == "--fixed-point") {
      (key == "--drop" ? drop : fixed_point) = true;
      continue;
    }
    if (k + 1 >= argc) break;
    const char* value = argv[++k];
    if (key == "--dim") dim = std::stoi(value);
    else if (key == "--side") side = std::stoi(value);
    else if (key == "--h-over-dx") h_over_dx = std::stod(value);
    else if (key == "--reps") reps = std::stoi(value);
  }
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  if (dim == 2) run<2>(side, h_over_dx, reps, drop, fixed_point);
  else run<3>(side, h_over_dx, reps, drop, fixed_point);
  return 0;
}
