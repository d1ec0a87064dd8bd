#!/usr/bin/env bash
# The main job: set up, build (Release), then run the paper's Section 2.1 impact in 3D (sphdrop's
# defaults), plot it and print a short report against the experiment and the paper's timeline.
set -euo pipefail
cd "$(dirname "$0")"
tools/setup.sh
build/sphdrop --version
out=out/impact
build/sphdrop run impact --out "$out" --force
/usr/bin/python3 app/plots/plot_run.py "$out" > /dev/null
/usr/bin/python3 tools/impact_report.py "$out"
echo
echo "The 2D run beside it: build/sphdrop run impact --dim 2 --out out/impact-2d"
