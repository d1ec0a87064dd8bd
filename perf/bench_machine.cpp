// Benchmark: the machine's limits as this build sees them, for perf/RESULTS.md's roofline.
//  - FP64 throughput, two ways, both on the engine's 8-lane batches (kernels/simd.hpp: one
//    512-bit register under AVX-512, four 128-bit ones in the portable SSE2 build):
//    independent chains a ← a·m + c as the engine's arithmetic runs (a multiply and an add: the
//    project builds with -ffp-contract=off, so no FMA), and the same chains as fused
//    multiply-adds (stdx::fma), the core's peak. 2 flops per lane and step either way.
//  - Memory bandwidth: the STREAM triad a = b + s c over arrays far larger than the caches
//    (bytes counted: 24 per element, read b and c, write a).
// Each figure is the median of repetitions, per thread count.
//
//   build/perf/bench_machine --threads 2
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <spdlog/fmt/fmt.h>

#include "kernels/simd.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Independent chains of batches: no dependency between k, so the chains hide the latency
// (16 registers of 8 lanes: 4 cycles of latency times 4 pipes at most).
constexpr int chains = 16;
template <bool fused>
double flops_per_second(int threads) {
  using sph::kernels::Batch;
  constexpr long iterations = 20'000'000;
  std::vector<double> sink(static_cast<std::size_t>(threads));
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(0, threads, [&](int t) {
    std::array<Batch, chains> a;
    for (int k = 0; k < chains; ++k) a[static_cast<std::size_t>(k)] = Batch(1.0 + 1e-3 * k + t);
    const Batch m(0.999999), c(1e-7);
    for (long i = 0; i < iterations; ++i)
#pragma GCC unroll 16  // every chain in its own register, not a load and store each step
      for (auto& x : a) {
        if constexpr (fused) x = sph::kernels::stdx::fma(x, m, c);
        else x = x * m + c;
      }
    double s = 0;
    for (const auto& x : a) s += sph::kernels::lane_sum(x);
    sink[static_cast<std::size_t>(t)] = s;
  });
  const double wall = seconds_since(t0);
  double keep = 0;
  for (double s : sink) keep += s;
  if (keep == 42.0) fmt::print("");  // keeps the chains alive
  return 2.0 * chains * sph::kernels::batch_lanes * iterations * threads / wall;
}

double triad_bytes_per_second(std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  const double s = 1.000001;
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, a.size(), 1 << 16), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) a[i] = b[i] + s * c[i];
  }, tbb::static_partitioner());
  return 24.0 * static_cast<double>(a.size()) / seconds_since(t0);
}
}  // namespace

int main(int argc, char** argv) {
  int threads = static_cast<int>(std::thread::hardware_concurrency());
  for (int k = 1; k + 1 < argc; k += 2)
    if (std::string(argv[k]) == "--threads") threads = std::stoi(argv[k + 1]);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  std::vector<double> flops, fused;
  for (int r = 0; r < 5; ++r) flops.push_back(flops_per_second<false>(threads)), fused.push_back(flops_per_second<true>(threads));

  const std::size_t n = std::size_t{1} << 25;  // 3 arrays of 256 MiB
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  std::vector<double> bandwidth;
  for (int r = 0; r < 7; ++r) bandwidth.push_back(triad_bytes_per_second(a, b, c));

  fmt::print("{} thread(s), {}: FP64 {:.1f} GFLOP/s as multiply and add, {:.1f} GFLOP/s as FMA (8-lane batch "
             "chains, medians of 5), triad {:.1f} GB/s (median of 7, 768 MiB)\n",
             threads, sph::kernels::simd_instruction_set(), median(flops) * 1e-9, median(fused) * 1e-9,
             median(bandwidth) * 1e-9);
  return 0;
}
