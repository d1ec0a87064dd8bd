#!/usr/bin/env bash
# The plot scripts of app/plots on small synthetic inputs: every expected PNG is written, is a
# PNG and is reported on stdout; missing inputs are skipped; a missing folder exits 2.
# Usage: test_plots.sh REPO_ROOT
set -euo pipefail

root=${1:?usage: test_plots.sh REPO_ROOT}
python=/usr/bin/python3
plots="$root/app/plots"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# Inputs in the formats sphdrop writes (headers as in the engine's probes and studies).
"$python" - "$work" <<'EOF'
import json, sys
from pathlib import Path
import numpy as np

work = Path(sys.argv[1])

def write_csv(path, header, columns):
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = np.column_stack(columns)
    path.write_text(header + "\n" + "".join(",".join(f"{v:.10g}" for v in r) + "\n" for r in rows))

def write_json(path, value):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(value, indent=2))

rng = np.random.default_rng(1)
t = np.linspace(-0.4, 16, 60)
rise = np.clip(np.sin(np.pi * np.clip(t, 0, 15) / 15), 0, None)

# A 2D impact run.
impact = work / "impact"
write_json(impact / "summary.json", {
    "scene": "impact", "dim": 2, "phi_max": 1.35, "t_phi_max_ms": 4.6, "contact_time_ms": None,
    "params": {"dx": 8e-5},
    "impact": {"paper": {"phi_max": 1.30, "t_phi_max_ms": 4.5, "contact_time_ms": 14.8}}})
write_csv(impact / "phi.csv",
          "t_ms,phi,phi_extent,contact_particles,com_height_m,com_vz_m_per_s,kinetic_J,surface_J,internal_J,gravity_J,dissipated_J",
          [t, 1.35 * rise, 1.4 * rise, np.round(30 * rise), 1e-3 * (1.5 - rise), -0.5 + rise,
           5e-4 * (1 - rise), 5e-4 + 2e-4 * rise, np.full_like(t, 2e-5), 5e-5 * (1 - 0.5 * rise), 3e-4 * rise])
angle = np.linspace(0, 2 * np.pi, 80)
for ms in ("00.00", "04.50", "14.80"):
    write_csv(impact / "snapshots" / f"t_{ms}ms.csv", "x_m,z_m",
              [1.1e-3 * np.cos(angle), 1.3e-3 + 1.1e-3 * np.sin(angle)])
write_json(impact / "stages.json", {"stages": [
    {"name": "neighbours", "seconds": 1.0, "calls": 10, "share": 0.25},
    {"name": "fluid_forces", "seconds": 3.0, "calls": 10, "share": 0.75}]})

# A 3D run of the probe scenes (oscillation, Laplace, shape, energy).
probes = work / "probes"
write_json(probes / "summary.json", {"scene": "oscillation", "dim": 3})
s = np.linspace(0, 20, 40)
write_csv(probes / "energy.csv", "t_ms,kinetic_J,internal_J,cohesion_J,gravity_J,total_J",
          [s, 1e-6 * np.exp(-s / 5), np.full_like(s, 1e-7), np.full_like(s, 2e-6), np.zeros_like(s),
           2.1e-6 + 1e-6 * np.exp(-s / 5)])
fit = 0.1 * np.exp(-s / 10) * np.cos(s)
write_csv(probes / "deformation.csv", "t_ms,deformation,fit", [s, fit + 0.005 * rng.standard_normal(s.size), fit])
radius = np.array([0.5e-3, 0.75e-3, 1e-3])
write_csv(probes / "laplace.csv", "radius_m,inverse_radius_per_m,pressure_jump_Pa,local_pressure_jump_Pa,laplace_Pa",
          [radius, 1 / radius, 0.144 / radius + 3, 0.1 / radius + 40, 0.144 / radius])
write_csv(probes / "shape.csv", "t_ms,mean_radius_m,circularity,equal_area_radius_m",
          [s, 1e-3 + 2e-5 * np.exp(-s / 4), 1 - 0.1 * np.exp(-s / 4), np.full_like(s, 1e-3)])
points = rng.uniform(-1e-3, 1e-3, (3000, 3))
points = points[np.linalg.norm(points, axis=1) < 1e-3] + [0, 0, 1.2e-3]
write_csv(probes / "snapshots" / "t_02.00ms.csv", "x_m,y_m,z_m", points.T)

# The Table 1 sweep; the verdict holds commas, as the study writes it.
table = work / "table1"
table.mkdir()
lines = ["We,v0_m_per_s,phi_max_experiment,phi_max_paper,nu_wall_paper,phi_max_sphdrop_paper_nu,error_paper_nu,"
         "phi_max_sphdrop_calibrated,error_calibrated,nu_wall_calibrated,verdict"]
for we, v0, exp, paper, nu in [(8.28, 0.526, 1.291, 1.294, 0.007), (8.75, 0.541, 1.30, 1.31, 0.01),
                               (12.69, 0.651, 1.438, 1.435, 0.03), (20.0, 0.818, 1.576, 1.578, 0.042)]:
    lines.append(f'{we},{v0},{exp},{paper},{nu},{exp * 1.2},0.2,{exp * 1.002},0.002,{nu * 1.5},'
                 f'"converged: phi_max {exp:.3f}, within 0.4%, after 6 runs"')
lines.append('27.5,0.953,1.756,1.758,0.048,1.45,-0.17,1.57,-0.11,1e-07,'
             '"not reachable: the largest phi_max over nu_wall in [1e-7, 10] m^2/s is 1.5700 at nu_wall = 1e-07 m^2/s < target 1.7560"')
(table / "table1.csv").write_text("\n".join(lines) + "\n")
write_json(table / "summary.json", {
    "fig5_parabola": {"a": 0.01, "b": -0.05, "c": 0.12, "r_squared": 0.97},
    "fig5_parabola_paper": {"a": -0.05, "b": 0.1, "c": 0.01, "r_squared": 0.95}})

# The wall-viscosity study.
wall = work / "wall"
tw = np.linspace(0, 8, 50)
write_csv(wall / "wall_viscosity.csv", "t_ms,phi_nu_1e-2,phi_nu_1e-4,phi_nu_1e-6",
          [tw, 1.2 * np.sin(tw / 5), 1.3 * np.sin(tw / 5), 1.4 * np.sin(tw / 5)])
write_json(wall / "summary.json", {"verdicts": [
    "1. curves coincide while phi < 1: holds (largest gap 0.0100 in phi before the first reaches 1 at 2.00 ms; holds if < 0.02)",
    "2. larger nu' gives smaller phi_max: holds (phi_max 1.2, 1.3, 1.4 for nu' = 1e-2, 1e-4, 1e-6 m^2/s)"]})
# A dam break.
dam = work / "dam"
write_json(dam / "summary.json", {"scene": "dam-break", "dim": 2})
T = np.linspace(0, 3.5, 30)
write_csv(dam / "dam_break.csv", "t_s,T,Z,column_height_m,H_over_2a",
          [T / 4.43, T, 1 + 0.9 * T, 2 - 0.5 * T, 1 - 0.25 * T])
write_csv(dam / "dam_break_vs_experiment.csv", "T,Z_experiment,Z_sphdrop,relative_error",
          [np.array([0.41, 1.19, 2.2]), np.array([1.11, 1.44, 2.56]), np.array([1.2, 1.7, 2.9]), np.array([0.08, 0.18, 0.13])])
(work / "empty").mkdir()
EOF

# run_and_check SCRIPT FOLDER PNG...: the script exits 0 and writes and reports each PNG.
run_and_check() {
  local script=$1 dir=$2
  shift 2
  local out
  out=$("$python" "$plots/$script" "$dir") || fail "$script $dir exited $?"
  for png in "$@"; do
    [[ -f $dir/$png ]] || fail "$script did not write $dir/$png"
    [[ $(head -c 4 "$dir/$png" | od -An -tx1 | tr -d ' \n') == 89504e47 ]] || fail "$dir/$png is not a PNG"
    grep -qxF "$dir/$png" <<<"$out" || fail "$script did not report $dir/$png"
  done
  [[ $(grep -c . <<<"$out" || true) -eq $# ]] || fail "$script $dir reported other than $# PNGs: $out"
}

run_and_check plot_run.py "$work/impact" phi.png energy.png snapshots.png stages.png
run_and_check plot_run.py "$work/probes" energy.png snapshots.png deformation.png laplace.png shape.png
run_and_check plot_run.py "$work/dam" dam_break.png
run_and_check plot_table1.py "$work/table1" table1.png fig5.png
run_and_check plot_wall_viscosity.py "$work/wall" fig4.png
for script in plot_run.py plot_table1.py plot_wall_viscosity.py; do
  run_and_check "$script" "$work/empty"  # every input missing: nothing written, no error
done

status=0
"$python" "$plots/plot_run.py" "$work/does-not-exist" 2>/dev/null || status=$?
[[ $status -eq 2 ]] || fail "plot_run.py on a missing folder exited $status, not 2"

echo "plot scripts: all checks passed"
