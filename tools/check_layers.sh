#!/usr/bin/env bash
# Fails (exit 1, naming file, line and include) when a layer includes from a layer above it.
# The layers, lowest first: kernels < engine < scenarios < app; perf/ (the benchmarks) sits on
# scenarios beside app. A file may include its own layer and those below; a quoted include that
# climbs out of its folder ("../") is refused too, since it would hide the layer it reaches.
#
#   tools/check_layers.sh REPO_ROOT
set -euo pipefail
root=${1:?usage: check_layers.sh REPO_ROOT}
cd "$root"

declare -A allowed=(
  [kernels]="kernels"
  [engine]="kernels engine"
  [scenarios]="kernels engine scenarios"
  [app]="kernels engine scenarios app"
  [perf]="kernels engine scenarios perf"
)
layers="kernels engine scenarios app perf"

bad=0
for layer in $layers; do
  [[ -d $layer ]] || continue
  while IFS=: read -r file line include; do
    target=${include#*\"}
    target=${target%%\"*}
    first=${target%%/*}
    if [[ $target == *../* ]]; then
      echo "$file:$line: \"$target\" climbs out of its folder; include it by its path from the repository root"
      bad=1
    elif [[ $target == */* && " $layers " == *" $first "* && " ${allowed[$layer]} " != *" $first "* ]]; then
      echo "$file:$line: $layer/ includes \"$target\" from $first/, a higher layer (allowed: ${allowed[$layer]})"
      bad=1
    fi
  done < <(grep -rn --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.in' \
             -E '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$layer" || true)
done
exit "$bad"
