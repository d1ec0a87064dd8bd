#!/usr/bin/env bash
# Planned studies (app/studies/unit_runner.hpp, plan_files.hpp) under GNU parallel: a coarse 2D
# Table 1 run directly, and planned, run unit by unit in a shuffled order two at a time
# (`parallel -j 2`) and collected, gives the same table1.csv byte for byte and the same checksum
# for every run. On the way: collect names the units not finished and writes nothing; a unit
# killed mid-way (SIGKILL) is redone when the plan runs again, the finished ones are not; a third
# run of the plan redoes nothing; --plan into a non-empty folder is refused.
# usage: test_plan.sh SPHDROP_BINARY
set -euo pipefail
sphdrop=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v parallel > /dev/null || fail "GNU parallel is not installed (tools/setup.sh installs it)"

# d0/dx = 11 in 2D, one thread a unit: about 5 s for the 5 rows and their calibrations.
coarse=(sweep table1 --dim 2 --quiet --set dx=0.2e-3 --threads 1)
plan=$tmp/plan
"$sphdrop" "${coarse[@]}" --out "$tmp/direct" > /dev/null 2>&1
"$sphdrop" "${coarse[@]}" --plan "$plan" > /dev/null
mapfile -t units < <(/usr/bin/python3 -c "import json,sys; [print(u['name']) for u in json.load(open(sys.argv[1]))['units']]" "$plan/plan.json")
[[ ${#units[@]} -eq 5 && $(wc -l < "$plan/jobs.txt") -eq 5 ]] || fail "expected 5 units and 5 job lines: ${units[*]}"
grep -qx '#SBATCH --array=1-5' "$plan/slurm-array.sh" || fail "slurm-array.sh is not an array of 5"

# Nothing has run yet: collect exits 2 naming every unit, and writes nothing.
code=0
err=$("$sphdrop" collect "$plan" 2>&1 > /dev/null) || code=$?
[[ $code -eq 2 ]] || fail "collect of an unrun plan exited $code, not 2"
for u in "${units[@]}"; do grep -q " $u" <<< "$err" || fail "collect does not name unit $u: $err"; done
[[ ! -e $plan/table1.csv ]] || fail "collect of an unrun plan wrote table1.csv"

# Two units run; the third is killed after its first run finished and before its summary.
sed -n '1,2p' "$plan/jobs.txt" | parallel -j 2 > /dev/null 2>&1
killed=${units[2]}
"$sphdrop" unit "$plan" "$killed" --threads 1 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 400); do [[ -f $plan/$killed/paper_nu/summary.json ]] && break; sleep 0.025; done
kill -KILL "$pid" 2> /dev/null || fail "unit $killed ended before it could be killed"
wait "$pid" 2> /dev/null || true
[[ -d $plan/$killed && ! -e $plan/$killed/summary.json ]] || fail "the killed unit left no half-written folder"
code=0
err=$("$sphdrop" collect "$plan" 2>&1 > /dev/null) || code=$?
[[ $code -eq 2 && $err == *"3 not finished: $killed ${units[3]} ${units[4]};"* ]] || fail "collect after a partial run: $err"

# The rerun, in a shuffled order: only the unfinished units run, the killed one from the start.
touch "$tmp/before-rerun"
shuf "$plan/jobs.txt" | parallel -j 2 > /dev/null 2>&1 || fail "a job of the rerun failed"
for u in "${units[@]:0:2}"; do
  [[ -z $(find "$plan/$u" -name summary.json -newer "$tmp/before-rerun") ]] || fail "finished unit $u was run again"
done
for u in "${units[@]:2}"; do
  [[ -n $(find "$plan/$u/summary.json" -newer "$tmp/before-rerun") ]] || fail "unit $u was not run"
done
[[ -n $(find "$plan/$killed/paper_nu/summary.json" -newer "$tmp/before-rerun") ]] || fail "killed unit $killed was not redone from the start"

# A third run of the plan finds everything finished.
touch "$tmp/before-third"
parallel -j 2 < "$plan/jobs.txt" > /dev/null 2>&1
[[ -z $(find "$plan" -name summary.json -newer "$tmp/before-third") ]] || fail "a finished plan was run again"

"$sphdrop" collect "$plan" > /dev/null 2>&1 || fail "collect of the finished plan exited $?"
cmp "$tmp/direct/table1.csv" "$plan/table1.csv" || fail "table1.csv differs between the direct and the planned sweep"
# Every run's checksum, by its folder under the study's.
/usr/bin/python3 - "$tmp/direct" "$plan" <<'PY' || fail "checksums differ"
import json, sys
from pathlib import Path
def checksums(root):
    root = Path(root)
    return {str(p.parent.relative_to(root)): json.loads(p.read_text())["checksum"]
            for p in root.glob("*/*/summary.json")}
direct, planned = checksums(sys.argv[1]), checksums(sys.argv[2])
assert len(direct) >= 10, f"only {len(direct)} runs"
assert direct == planned, {k: (direct.get(k), planned.get(k)) for k in direct.keys() | planned.keys() if direct.get(k) != planned.get(k)}
print(f"{len(direct)} runs, the same checksums")
PY

# --plan into a folder that is not empty is refused, and leaves it as it was.
cp "$plan/plan.json" "$tmp/plan.json"
code=0
"$sphdrop" "${coarse[@]}" --plan "$plan" 2> "$tmp/err" > /dev/null || code=$?
[[ $code -eq 2 ]] && grep -q "is not empty" "$tmp/err" || fail "--plan into a non-empty folder: exit $code, $(cat "$tmp/err")"
cmp -s "$tmp/plan.json" "$plan/plan.json" || fail "a refused --plan changed plan.json"
echo "ok: table1 direct and planned (parallel -j 2, killed and rerun) are the same"
