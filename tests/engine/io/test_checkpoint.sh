#!/usr/bin/env bash
# Checkpoints (scenarios/run/checkpoint.cpp, scenarios/writers/checkpoint_writer.hpp): a run killed with SIGKILL mid-way and resumed with
# `sphdrop run --resume DIR` ends with the same checksum and the same phi.csv as an uninterrupted
# run; SIGINT stops a run at the end of a step with a checkpoint and a non-zero exit, and it too
# resumes to the same end.  usage: test_checkpoint.sh SPHDROP_BINARY
set -euo pipefail
sphdrop=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=(run impact --dim 2 --quiet --set dx=0.08e-3 --set t_end=6e-3 --set frame_every=1e-3)
checksum() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['checksum'])" "$1/summary.json"; }

"$sphdrop" "${args[@]}" --out "$tmp/full" 2>/dev/null
expected=$(checksum "$tmp/full")

# Waits for the run's first checkpoint, then a little longer, and sends the signal.
interrupt() {  # signal folder
  local signal=$1 folder=$2
  "$sphdrop" "${args[@]}" --checkpoint-every 1e-3 --out "$folder" 2>/dev/null &
  local pid=$!
  for _ in $(seq 600); do [[ -f "$folder/checkpoint.bin" ]] && break; sleep 0.05; done
  [[ -f "$folder/checkpoint.bin" ]] || { echo "no checkpoint was written"; exit 1; }
  sleep 0.3
  kill "-$signal" "$pid"
  local code=0
  wait "$pid" || code=$?
  echo "$code"
}

code=$(interrupt KILL "$tmp/killed")
[[ $code -ne 0 ]] || { echo "the run ended before SIGKILL reached it: lengthen it"; exit 1; }
[[ ! -f "$tmp/killed/summary.json" ]] || { echo "a killed run left a summary"; exit 1; }
"$sphdrop" run --resume "$tmp/killed" --quiet 2>/dev/null
[[ $(checksum "$tmp/killed") == "$expected" ]] || { echo "SIGKILL + resume: checksum differs"; exit 1; }
cmp -s "$tmp/full/phi.csv" "$tmp/killed/phi.csv" || { echo "SIGKILL + resume: phi.csv differs"; exit 1; }
[[ $(grep -c DataSet "$tmp/killed/frames/frames.pvd") == $(grep -c DataSet "$tmp/full/frames/frames.pvd") ]] ||
  { echo "SIGKILL + resume: frame index differs"; exit 1; }

code=$(interrupt INT "$tmp/interrupted")
[[ $code -eq 1 ]] || { echo "SIGINT: expected exit 1, got $code"; exit 1; }
/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['interrupted']; sys.exit('resume with: sphdrop run --resume' not in s)" \
  "$tmp/interrupted/summary.json" || { echo "SIGINT: the summary does not say how to resume"; exit 1; }
"$sphdrop" run --resume "$tmp/interrupted" --quiet 2>/dev/null
[[ $(checksum "$tmp/interrupted") == "$expected" ]] || { echo "SIGINT + resume: checksum differs"; exit 1; }

# A folder without a checkpoint is bad input.
code=0
"$sphdrop" run --resume "$tmp/full" --quiet 2>/dev/null || code=$?
[[ $code -eq 2 ]] || { echo "resume without a checkpoint: expected exit 2, got $code"; exit 1; }
echo "ok: killed and interrupted runs resume to checksum $expected"
