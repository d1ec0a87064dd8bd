#!/usr/bin/env bash
# The main job: set up, build (Release), then run sphdrop.
set -euo pipefail
cd "$(dirname "$0")"
tools/setup.sh
build/sphdrop --version
build/sphdrop scenes
