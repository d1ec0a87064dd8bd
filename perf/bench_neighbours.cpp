// Neighbour rebuild benchmark: the cost of one NeighbourRebuild::update, split into its parts
// (spatial sort, index build, queries + CSR fill), for the cell list and the KD-tree, on a
// jittered lattice of fluid particles in 2D and 3D. Prints one Markdown table to stdout.
//
//   bench_neighbours [--threads N] [--max-n N] [--reps R]
#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "engine/cell_grid.hpp"
#include "engine/cell_list.hpp"
#include "engine/kdtree_search.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"

namespace {

using namespace sph::engine;

// The geometry of a typical scene, in units of the particle spacing dx.
constexpr double spacing = 1.0;
constexpr double jitter = 0.1 * spacing;          // breaks the lattice's exact distance ties
constexpr double narrow_radius = 2.6 * spacing;   // 2h with h = 1.3 dx (the 3D default until 2026-12-13)
constexpr double wide_radius = 4.68 * spacing;    // 3.6h: cohesion kernel support
constexpr std::uint64_t lattice_seed = 20240501;  // fixed: every run measures the same points
constexpr double fluid_density = 1000.0;

constexpr std::size_t sizes[] = {10'000, 100'000, 1'000'000};
// 3D at 1e6 particles takes seconds per repetition; three keep the run within minutes.
constexpr std::size_t large_case = 1'000'000;
constexpr int large_case_reps = 3;

struct Options {
  int threads = 0;  // 0: oneTBB's default (every core)
  std::size_t max_n = large_case;
  int reps = 5;
};

constexpr const char* usage_line = "usage: bench_neighbours [--threads N] [--max-n N] [--reps R]\n";

[[noreturn]] void usage_error(const char* message) {
  std::fprintf(stderr, "bench_neighbours: %s\n%s", message, usage_line);
  std::exit(2);
}

long positive_integer(const char* text) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < 1) usage_error("option values must be positive integers");
  return value;
}

Options parse_options(int argc, char** argv) {
  Options options;
  for (int a = 1; a < argc; ++a) {
    const std::string_view flag = argv[a];
    if (flag == "--help" || flag == "-h") {
      std::fputs(usage_line, stdout);
      std::exit(0);
    }
    if (a + 1 >= argc) usage_error("missing value after an option");
    const long value = positive_integer(argv[++a]);
    if (flag == "--threads") options.threads = static_cast<int>(value);
    else if (flag == "--max-n") options.max_n = static_cast<std::size_t>(value);
    else if (flag == "--reps") options.reps = static_cast<int>(value);
    else usage_error("unknown option");
  }
  return options;
}

// ---- Input --------------------------------------------------------------------------------

// side^D points (side = round(target^(1/D))) on a lattice of spacing dx, each moved by a uniform
// jitter in [-0.1, 0.1] dx per axis; listed in lattice (row-major) order, as a scene creates them.
template <int D>
Particles<D> jittered_lattice(std::size_t target_n) {
  const auto side = static_cast<std::size_t>(std::lround(std::pow(double(target_n), 1.0 / D)));
  std::size_t n = 1;
  for (int d = 0; d < D; ++d) n *= side;
  std::mt19937_64 rng(lattice_seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  const double mass = fluid_density * std::pow(spacing, D);
  Particles<D> p;
  for (std::size_t k = 0; k < n; ++k) {
    Vec<D> x;
    std::size_t rest = k;
    for (int d = 0; d < D; ++d, rest /= side) x[d] = double(rest % side) * spacing + offset(rng);
    p.add(Kind::Fluid, mass, x, Vec<D>::Zero(), fluid_density);
  }
  return p;
}

// ---- Timing -------------------------------------------------------------------------------

using Clock = std::chrono::steady_clock;

template <class F>
double elapsed_ms(F&& work) {
  const auto start = Clock::now();
  work();
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  const std::size_t mid = samples.size() / 2;
  return samples.size() % 2 ? samples[mid] : 0.5 * (samples[mid - 1] + samples[mid]);
}

// The rebuild's sort, exactly as NeighbourRebuild::update does it.
template <int D>
void spatial_sort(Particles<D>& p) {
  const auto [lo, hi] = bounding_box<D>(p.position, wide_radius);
  const CellGrid<D> grid(lo, hi, wide_radius);
  p.permute(spatial_order<D>(grid, p.position, p.id));
}

// Each repetition sorts a fresh copy of the lattice-ordered particles: sorting the already sorted
// result again would measure a different (cheaper) case. The copy is not timed.
template <int D>
double median_sort_ms(const Particles<D>& lattice, int reps) {
  std::vector<double> samples;
  for (int r = 0; r < reps; ++r) {
    Particles<D> p = lattice;
    samples.push_back(elapsed_ms([&] { spatial_sort(p); }));
  }
  return median(samples);
}

struct SearchTiming {
  double index_ms, query_ms;
  std::size_t near_entries, all_entries;  // to check the two searches agree
};

// One search object, one list and one workspace across the repetitions, as NeighbourRebuild
// keeps them (without the workspace each repetition paid for first touching its blocks' pages:
// in 3D at 1e5 particles most of the time).
template <int D>
SearchTiming time_search(NeighbourSearch<D>& search, const Particles<D>& p, int reps) {
  std::vector<double> index_samples, query_samples;
  NeighbourList list;
  NeighbourListWorkspace workspace;
  for (int r = 0; r < reps; ++r) {
    index_samples.push_back(elapsed_ms([&] { search.build(p.position, wide_radius, p.kind); }));
    query_samples.push_back(elapsed_ms([&] {
      build_neighbour_list<D>(search, p.position, p.kind, narrow_radius, wide_radius, list, workspace);
    }));
  }
  std::size_t near = 0;
  for (const auto& row : list.rows) near += row.wide_begin - row.begin;
  return {median(index_samples), median(query_samples), near, list.entries()};
}

// ---- Report -------------------------------------------------------------------------------

struct CaseResult {
  int dimension;
  std::size_t n;
  double sort_ms;
  SearchTiming cell, kd;
};

template <int D>
CaseResult measure(std::size_t target_n, int reps) {
  const Particles<D> lattice = jittered_lattice<D>(target_n);
  const double sort_ms = median_sort_ms(lattice, reps);
  Particles<D> sorted = lattice;
  spatial_sort(sorted);  // both searches run on sorted particles, as in the engine
  CellListSearch<D> cell;
  KdTreeSearch<D> kd;
  return {D, sorted.size(), sort_ms, time_search<D>(cell, sorted, reps), time_search<D>(kd, sorted, reps)};
}

std::string format_ms(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, ms < 10 ? "%.2f" : ms < 100 ? "%.1f" : "%.0f", ms);
  return text;
}

void print_header(const Options& options) {
  const auto threads = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  std::printf("Neighbour rebuild, %zu thread(s); jittered lattice dx = %g, radii %g / %g dx; "
              "median of %d reps (%d for 3D at %zu); times in ms.\n",
              threads, spacing, narrow_radius, wide_radius, options.reps, std::min(options.reps, large_case_reps),
              large_case);
  std::printf("Ratio = kd-tree (index + queries) / cell list (index + queries): above 1, the cell list is faster.\n\n");
  std::printf("| D | N | entries/particle (narrow, all) | sort | cell index | cell queries | kd index | kd queries "
              "| kd/cell |\n|---|---|---|---|---|---|---|---|---|\n");
}

void print_row(const CaseResult& c) {
  const double n = double(c.n);
  const double ratio = (c.kd.index_ms + c.kd.query_ms) / (c.cell.index_ms + c.cell.query_ms);
  std::printf("| %d | %zu | %.1f, %.1f | %s | %s | %s | %s | %s | %.2f |\n", c.dimension, c.n,
              double(c.cell.near_entries) / n, double(c.cell.all_entries) / n, format_ms(c.sort_ms).c_str(),
              format_ms(c.cell.index_ms).c_str(), format_ms(c.cell.query_ms).c_str(),
              format_ms(c.kd.index_ms).c_str(), format_ms(c.kd.query_ms).c_str(), ratio);
  std::fflush(stdout);
}

bool searches_agree(const CaseResult& c) {
  if (c.cell.near_entries == c.kd.near_entries && c.cell.all_entries == c.kd.all_entries) return true;
  std::fprintf(stderr, "bench_neighbours: %dD N=%zu: cell list and KD-tree found different neighbour counts\n",
               c.dimension, c.n);
  return false;
}

template <int D>
bool run_dimension(const Options& options) {
  bool agree = true;
  for (std::size_t target_n : sizes) {
    if (target_n > options.max_n) continue;
    const bool large = D == 3 && target_n >= large_case;
    const int reps = large ? std::min(options.reps, large_case_reps) : options.reps;
    const CaseResult result = measure<D>(target_n, reps);
    print_row(result);
    agree = searches_agree(result) && agree;
  }
  return agree;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  std::optional<tbb::global_control> thread_limit;
  if (options.threads > 0)
    thread_limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(options.threads));
  print_header(options);
  const bool agree_2d = run_dimension<2>(options);
  const bool agree_3d = run_dimension<3>(options);
  return agree_2d && agree_3d ? 0 : 1;
}
