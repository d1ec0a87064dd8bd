#!/usr/bin/env bash
# Installs what a single-node Slurm needs (Debian's slurm-wlm: slurmctld, slurmd, the client
# commands; munge for its authentication), only what is missing. Heavy, so not in setup.sh: the
# Slurm test (tests/app/studies/test_slurm.sh) calls it. Exit 0 when everything is installed.
set -euo pipefail

packages=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]})) || exit 0
echo "sphdrop: installing ${missing[*]}" >&2
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
# The packages' own services are not started here (no init system in a container; the test
# starts the daemons itself, on its own configuration).
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
