// Benchmark: the whole SPH step and each pairwise stage, on a block of water (a jittered
// lattice, cohesion on, no wall) of N particles in 2D or 3D. Reports wall time per step,
// particle-steps per second, and for every stage its seconds per step and, for the pairwise
// ones, the pairs it evaluated (list entries within the kernel support) per second.
//
//   build/perf/bench_step --dim 3 --n 100000 --threads 2 --steps 20
#include <oneapi/tbb/global_control.h>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <string>

#include "engine/diagnostics.hpp"
#include "engine/simulation.hpp"
#include "scenarios/tension.hpp"

using namespace sph;

namespace {
struct Options {
  int dim = 3;
  long n = 100000;
  int threads = 0;
  int steps = 20;
  double skin = 0.3;  // in dx, the engine default
};

Options parse(int argc, char** argv) {
  Options o;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--dim") o.dim = std::stoi(value);
    else if (key == "--n") o.n = std::stol(value);
    else if (key == "--threads") o.threads = std::stoi(value);
    else if (key == "--steps") o.steps = std::stoi(value);
    else if (key == "--skin") o.skin = std::stod(value);
    else throw std::invalid_argument("unknown option " + key);
  }
  return o;
}

// Water at dx = 0.1 mm, h = 1.3 dx in 3D (the 3D default until 2026-12-13, kept so that the
// figures in perf/RESULTS.md stay comparable; the default is now 2.0 dx) and 2.0 dx in 2D, σ = 0.072 N/m.
engine::Model water(int dim, double dx, double skin) {
  engine::Model m;
  m.dx = dx;
  m.h = (dim == 2 ? 2.0 : 1.3) * dx;
  m.tension_h = 1.8 * m.h;
  m.cohesion = true;
  m.cohesion_k = scenarios::continuum_k(dim, 0.072, 1000.0, m.tension_h);
  m.sigma_for_time_step = 0.072;
  m.c0 = 20.0;
  m.skin = skin * dx;
  for (int d = 0; d < 3; ++d) m.domain_lo[d] = -1.0, m.domain_hi[d] = 1.0;
  return m;
}

template <int D>
engine::Particles<D> jittered_block(long n, double dx) {
  const long side = std::lround(std::pow(static_cast<double>(n), 1.0 / D));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.05 * dx, 0.05 * dx);
  engine::Particles<D> p;
  std::array<long, D> k{};
  auto visit = [&](auto&& self, int d) -> void {
    if (d == D) {
      engine::Vec<D> x;
      for (int c = 0; c < D; ++c) x[c] = (k[c] + 0.5) * dx + jitter(rng);
      p.add(engine::Kind::Fluid, 1000.0 * std::pow(dx, D), x, engine::Vec<D>::Zero(), 1000.0);
      return;
    }
    for (k[d] = 0; k[d] < side; ++k[d]) self(self, d + 1);
  };
  visit(visit, 0);
  return p;
}

// Pairs within the support of each pairwise stage's kernel, per step.
template <int D>
std::map<std::string, double> pair_counts(const engine::Simulation<D>& sim) {
  // The block is all fluid, so the fluid rows are every row.
  const double narrow = sim.model().narrow_support();
  return {{"density_update", engine::fluid_pairs_within(sim, engine::Segment::Near, narrow)},
          {"fluid_forces", engine::fluid_pairs_within(sim, engine::Segment::FluidNear, narrow)},
          {"cohesion", engine::cohesion_pairs(sim)}};
}

template <int D>
void run(const Options& o) {
  const double dx = 1e-4;
  engine::Simulation<D> sim(jittered_block<D>(o.n, dx), water(D, dx, o.skin));
  for (int s = 0; s < 3; ++s) sim.step();  // warm-up: first touches, the first rebuild
  sim.graph().reset_times();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < o.steps; ++s) sim.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto pairs = pair_counts(sim);
  const std::size_t n = sim.particles().size();
  fmt::print("{}D, {} particles, {} threads, {} steps: {:.4f} s/step, {:.3g} particle-steps/s, {} rebuilds\n", D, n,
             o.threads, o.steps, wall / o.steps, n * o.steps / wall, sim.rebuilds());
  fmt::print("| stage | s/step | share | pairs/step | pairs/s |\n|---|---|---|---|---|\n");
  double total = 0;
  for (const auto& t : sim.graph().times()) total += t.seconds;
  for (const auto& t : sim.graph().times()) {
    const auto it = pairs.find(t.name);
    const std::string p = it == pairs.end() ? "" : fmt::format("{:.3g}", it->second);
    const std::string rate = it == pairs.end() ? "" : fmt::format("{:.3g}", it->second * o.steps / t.seconds);
    fmt::print("| {} | {:.5f} | {:.1f}% | {} | {} |\n", t.name, t.seconds / o.steps, 100 * t.seconds / total, p, rate);
  }
}
}  // namespace

int main(int argc, char** argv) {
  try {
    Options o = parse(argc, argv);
    spdlog::set_level(spdlog::level::warn);
    if (o.threads <= 0) o.threads = static_cast<int>(std::thread::hardware_concurrency());
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));
    if (o.dim == 2) run<2>(o);
    else run<3>(o);
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_step: {}\n", e.what());
    return 2;
  }
  return 0;
}
