#!/usr/bin/python3
"""A short report of an impact run (the main job of ./run.sh): sphdrop's phi_max against the
experiment's Table 1 row of the run's Weber number (where there is one), its time and the contact
time against the paper's timeline and Richard, Clanet & Quere's (2002) 2.6 sqrt(rho R^3 / sigma),
the rebound at lift-off, the run's size and cost, and where its plots and frames are.
usage: impact_report.py OUT_DIR"""
import csv
import json
import math
import os
import sys

TABLE1 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "experiment", "table1.csv")


def experiment_row(we):
    """The Table 1 row within 1% of this Weber number, or None."""
    for row in csv.DictReader(open(TABLE1)):
        if abs(float(row["We"]) / we - 1) < 0.01:
            return row
    return None


def main(out):
    s = json.load(open(os.path.join(out, "summary.json")))
    paper = s["impact"]["paper"]
    phi, t_max, contact = s["phi_max"], s["t_phi_max_ms"], s["contact_time_ms"]
    p = s["params"]
    print(f"\nsphdrop impact, {s['dim']}D: d0 = {p['d0'] * 1e3:g} mm, v0 = {p['v0']:g} m/s, dx = {p['dx'] * 1e3:g} mm, "
          f"nu' = {p['nu_wall']:g} m^2/s (spreading), {p['nu_wall_recoil']:g} m^2/s (recoil)")
    we = p["rho0"] * p["v0"] ** 2 * p["d0"] / p["sigma"]
    row = experiment_row(we)
    if row:
        experiment = float(row["phi_max_experiment"])
        print(f"  phi_max        {phi:.3f}   experiment {experiment:.3f} at We {float(row['We']):g} (Table 1), "
              f"paper {float(row['phi_max_paper_sim']):.3f}: {100 * (phi / experiment - 1):+.1f}% against the experiment")
    else:
        print(f"  phi_max        {phi:.3f}   (We {we:.3g}: no Table 1 row to compare with)")
    if "phi_spread_max" in s:
        print(f"  spread         {s['phi_spread_max']:.3f}   the largest diameter of all the fluid over d0 (as seen from above)")
    print(f"  time of max    {t_max:.2f} ms   paper's timeline: maximum contact at ~{paper['t_phi_max_ms']} ms")
    if contact is None:
        print(f"  contact time   the drop had not left the wall at the end ({s['sim_time_s'] * 1e3:.1f} ms)")
    else:
        tau = 2.6 * math.sqrt(p["rho0"] * (p["d0"] / 2) ** 3 / p["sigma"]) * 1e3
        print(f"  contact time   {contact:.2f} ms   paper's timeline: lift-off at ~{paper['contact_time_ms']} ms "
              "(for the experiment's 2.67 mm drop; t ~ d^1.5 gives ~10.9 ms at 2.18 mm); "
              f"2.6 sqrt(rho R^3/sigma) = {tau:.1f} ms: {100 * (contact / tau - 1):+.0f}%")
    calibration = s["impact"].get("wall_viscosity_calibration")
    if calibration:
        print(f"  nu' = {calibration['nu_wall_m2_per_s']:g} m^2/s is sphdrop's calibrated value; the paper's "
              f"{s['impact']['paper_wall_viscosity_m2_per_s']:g} m^2/s gives phi_max = "
              f"{calibration['phi_max_with_paper_nu_wall']:.3f} on sphdrop's wall")
    rebound = s["impact"].get("rebound")
    if rebound:
        print(f"  rebound        centre of mass at {rebound['com_vertical_velocity_at_liftoff_m_per_s']:.3f} m/s at lift-off, "
              f"{rebound['com_speed_at_contact_m_per_s']:.3f} m/s at contact: restitution {rebound['restitution']:.2f}")
    print(f"  {s['particles']} particles ({s['fluid_particles']} fluid), {s['steps']} steps, "
          f"{s['wall_time_s']:.1f} s on {s['threads']} threads")
    plots = sorted(f for f in os.listdir(out) if f.endswith(".png"))
    print(f"  plots: {', '.join(os.path.join(out, f) for f in plots)}")
    if os.path.isdir(os.path.join(out, "frames")):
        print(f"  frames: {os.path.join(out, 'frames', 'frames.pvd')} (open in ParaView)")


if __name__ == "__main__":
    main(sys.argv[1])
