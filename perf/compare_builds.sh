#!/usr/bin/env bash
# Times two builds of sphdrop against each other on the same machine, alternating runs so that
# drifts in the machine's speed fall on both: the 3D step benchmark on 1 and 2 threads, a short
# 3D impact, the 2D Section 2.1 impact and the dam break in benchmark mode. Prints one line per
# run; the medians go into perf/RESULTS.md by hand.
#
#   perf/compare_builds.sh OLD_BUILD_DIR NEW_BUILD_DIR [repetitions]
set -euo pipefail
old=$1 new=$2 reps=${3:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

bench() {  # build, threads
  "$1/perf/bench_step" --dim 3 --n 100000 --threads "$2" --steps 10 |
    awk -F'|' -v b="$1" -v t="$2" '/s\/step,/{split($0, w, " "); s=w[8]} /density_update|fluid_forces|cohesion/{p=p $2 $6}
      END{printf "bench_step 3D 1e5 %s threads %s: %s s/step |%s\n", t, b, s, p}'
}
run() {  # build, label, args...
  local build=$1 label=$2
  shift 2
  "$build/sphdrop" --threads 2 run "$@" --quiet --force --out "$out/run" > /dev/null
  python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(f'{sys.argv[2]} {sys.argv[3]}: {s[\"wall_time_s\"]:.2f} s, {s[\"steps\"]} steps, checksum {s[\"checksum\"]}')" \
    "$out/run/summary.json" "$label" "$build"
}
for r in $(seq "$reps"); do
  for b in "$old" "$new"; do
    bench "$b" 1
    bench "$b" 2
    run "$b" "impact 3D to 3 ms" impact --set t_end=3e-3
    run "$b" "impact 2D (Section 2.1)" impact --dim 2
    run "$b" "dam-break 2000 steps" dam-break --dim 2 --set steps=2000
  done
done
