#!/usr/bin/env bash
# Builds the benchmarks (Release) and runs each one, printing its Markdown tables; the numbers go
# into perf/RESULTS.md by hand. One section per benchmark: append new ones at the end.
#
#   perf/run_benchmarks.sh            # build dir: build/
#   BUILD_DIR=build-x perf/run_benchmarks.sh
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${BUILD_DIR:-build}
jobs=$(nproc 2>/dev/null || echo 2)

# Configures only when the build folder is new, so an existing configuration (and its other
# targets) is left as it is; the build itself is incremental.
build_target() {
  [[ -f "$build_dir/CMakeCache.txt" ]] || cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j "$jobs" --target "$1" >/dev/null
  grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$build_dir/CMakeCache.txt" ||
    echo "warning: $build_dir is not a Release build; timings will not be comparable" >&2
}

section() { printf '\n## %s\n\n' "$1"; }

# ---- The machine and its state, before and after the benchmarks -----------------------------
# The same VM has given the same binary a third of its usual speed for minutes, and its CPU
# model changes between sessions (perf/RESULTS.md, "Another machine, and its states"): every run
# records the CPU and bench_machine's peak and bandwidth on 1 and 2 threads at its start and its
# end. Compare timings only between runs whose machine lines agree.
machine_state() {
  section "Machine, $1 ($(date -u '+%Y-%m-%d %H:%M UTC'))"
  build_target bench_machine
  lscpu | grep -E '^(Model name|CPU family|Model|CPU\(s\)|Hypervisor vendor):' | tr -s ' '
  for threads in 1 2; do "$build_dir/perf/bench_machine" --threads "$threads"; done
}
machine_state "before"
trap 'machine_state "after"' EXIT

# ---- Neighbour rebuild: sort, index build, queries + CSR fill; cell list vs KD-tree ----------
section "Neighbour rebuild"
build_target bench_neighbours
for threads in 1 2; do
  "$build_dir/perf/bench_neighbours" --threads "$threads"
  echo
done

# ---- The whole step and each pairwise stage: particle-steps/s, pairs/s, shares ---------------
section "Step and pairwise stages"
build_target bench_step
for dim in 2 3; do
  for n in 10000 100000 1000000; do
    steps=20
    [[ $n -ge 1000000 ]] && steps=4
    for threads in 1 2; do
      "$build_dir/perf/bench_step" --dim "$dim" --n "$n" --threads "$threads" --steps "$steps"
      echo
    done
  done
done

