#include "memory_estimate.hpp"

#include <oneapi/tbb/task_arena.h>
#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "neighbour_list.hpp"
#include "particles.hpp"

namespace sph::engine {

namespace {
// Lattice points of spacing dx within radius r of a point (the point itself excluded).
double partners(int dim, double r, double dx) {
  const double q = r / dx;
  return (dim == 3 ? 4.0 / 3.0 * std::numbers::pi * q * q * q : std::numbers::pi * q * q) - 1.0;
}

template <int D>
double bytes_per_particle() {
  double bytes = 0;
  Particles<D>{}.for_each_field([&](const auto& field) { bytes += sizeof(typename std::decay_t<decltype(field)>::value_type); });
  // The particles and the rebuild's spare copy, then the stages' own per-particle arrays
  // (accelerations and rates: about two vectors and two scalars).
  return 2 * bytes + 2 * sizeof(Vec<D>) + 2 * sizeof(double);
}

std::string gigabytes(double bytes) { return fmt::format("{:.2f} GB", bytes / 1e9); }
}  // namespace

template <int D>
MemoryEstimate estimate_memory(std::size_t fluid, std::size_t wall, const Model& model) {
  MemoryEstimate e;
  e.dim = D, e.fluid = fluid, e.wall = wall;
  const double near_radius = model.narrow_support() + model.skin;
  e.fluid_near = partners(D, near_radius, model.dx);
  e.fluid_wide = model.needs_wide_list() ? std::max(partners(D, model.wide_support() + model.skin, model.dx), e.fluid_near) : e.fluid_near;
  e.wall_near = wall > 0 ? 0.5 * e.fluid_near : 0.0;
  const double n = static_cast<double>(fluid + wall);
  e.entries = fluid * e.fluid_wide + wall * e.wall_near;
  // The cluster list: one 4-byte partner per cluster pair, each pair of clusters once; a pair of
  // clusters holds 64 particle pairs, about half of them within the radius (perf/RESULTS.md).
  const double wide_partners = model.cohesion ? partners(D, model.wide_support() + model.skin, model.dx) : 0.0;
  e.cluster_pairs = fluid * wide_partners / 64.0;
  // The cohesion's fixed-point sums: one D-vector per particle and thread (fixed_point_sum.hpp).
  const double threads = std::max(1, tbb::this_task_arena::max_concurrency());
  e.particle_bytes = n * (bytes_per_particle<D>() + (model.cohesion ? threads * D * sizeof(std::int64_t) : 0.0));
  e.list_bytes = e.entries * sizeof(std::uint32_t) + n * sizeof(NeighbourList::Row) + e.cluster_pairs * sizeof(std::uint32_t);
  e.workspace_bytes = e.entries * sizeof(std::uint32_t) + n * sizeof(NeighbourList::Row);  // the clusters' is small
  const double near_entries = fluid * e.fluid_near + wall * e.wall_near;
  e.cache_bytes = model.integrator == Integrator::KickDriftKick ? near_entries * sizeof(double) : 0.0;
  return e;
}

template MemoryEstimate estimate_memory<2>(std::size_t, std::size_t, const Model&);
template MemoryEstimate estimate_memory<3>(std::size_t, std::size_t, const Model&);

std::optional<double> available_memory() {
  if (const char* limit = std::getenv("SPHDROP_MEMORY_LIMIT"); limit && *limit) {
    char* end = nullptr;
    const double bytes = std::strtod(limit, &end);
    if (end && *end == '\0' && bytes > 0) return bytes;
  }
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    double kilobytes = 0;
    if (words >> key >> kilobytes && key == "MemAvailable:") return kilobytes * 1024.0;
  }
  return std::nullopt;
}

std::string describe(const MemoryEstimate& e, std::optional<double> available) {
  std::string text = fmt::format(
      "particles: {} ({} fluid, {} wall), {}D\n"
      "neighbour-list entries: {:.4g} (a fluid row {:.0f}, of them {:.0f} within the pressure kernel's radius; "
      "a wall row {:.0f}); cluster pairs: {:.4g}\n"
      "memory: particles {}, neighbour list {}, its build workspace {}, kdk pair cache {}: {} in all\n",
      e.fluid + e.wall, e.fluid, e.wall, e.dim, e.entries, e.fluid_wide, e.fluid_near, e.wall_near, e.cluster_pairs,
      gigabytes(e.particle_bytes), gigabytes(e.list_bytes), gigabytes(e.workspace_bytes), gigabytes(e.cache_bytes),
      gigabytes(e.total_bytes()));
  text += available ? fmt::format("available: {}\n", gigabytes(*available)) : std::string("available: unknown\n");
  return text;
}

}  // namespace sph::engine
