#!/usr/bin/env bash
# tools/check_layers.sh: the repository passes it, and a tree with an upward include (engine/
# including app/, scenarios/ including perf/) or an include climbing out with ../ fails it,
# naming each offending file.
#
#   tests/tools/test_check_layers.sh REPO_ROOT
set -euo pipefail
root=${1:?usage: test_check_layers.sh REPO_ROOT}
check="$root/tools/check_layers.sh"

bash "$check" "$root" || { echo "FAIL: the repository has an upward include"; exit 1; }

tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree"/engine/stages "$tree"/scenarios "$tree"/app/cli
printf '#include "engine/model.hpp"\n#include "kernels/cubic_spline.hpp"\n' > "$tree/engine/fine.cpp"
printf '#include "app/cli/commands.hpp"\n' > "$tree/engine/stages/up.cpp"
printf '#include "perf/bench.hpp"\n' > "$tree/scenarios/up.hpp"
printf '#include "../app/cli/commands.hpp"\n' > "$tree/scenarios/climbs.cpp"
printf '#include "scenarios/runner.hpp"\n' > "$tree/app/cli/fine.cpp"
set +e
report=$(bash "$check" "$tree")
status=$?
set -e
[[ $status -eq 1 ]] || { echo "FAIL: upward includes passed the check (exit $status)"; exit 1; }
for offender in engine/stages/up.cpp scenarios/up.hpp scenarios/climbs.cpp; do
  grep -q "^$offender:1:" <<<"$report" || { echo "FAIL: $offender not named in: $report"; exit 1; }
done
if grep -q 'fine.cpp' <<<"$report"; then echo "FAIL: an allowed include was refused: $report"; exit 1; fi
echo "layers: ok"
