#!/usr/bin/python3
"""A short report of an impact run (the main job of ./run.sh): sphdrop's phi_max, its time and the
contact time against the experiment and the paper's timeline, the run's size and cost, and where
its plots and frames are.  usage: impact_report.py OUT_DIR"""
import json
import os
import sys


def main(out):
    s = json.load(open(os.path.join(out, "summary.json")))
    paper = s["impact"]["paper"]
    phi, t_max, contact = s["phi_max"], s["t_phi_max_ms"], s["contact_time_ms"]
    p = s["params"]
    print(f"\nsphdrop impact, {s['dim']}D: d0 = {p['d0'] * 1e3:g} mm, v0 = {p['v0']:g} m/s, dx = {p['dx'] * 1e3:g} mm, "
          f"nu' = {p['nu_wall']:g} m^2/s (spreading), {p['nu_wall_recoil']:g} m^2/s (recoil)")
    print(f"  phi_max        {phi:.3f}   experiment 1.30 (Li 2010), paper 1.31: {100 * (phi / 1.30 - 1):+.1f}% "
          "against the experiment")
    if "phi_spread_max" in s:
        print(f"  spread         {s['phi_spread_max']:.3f}   the largest diameter of all the fluid over d0 (as seen from above)")
    print(f"  time of max    {t_max:.2f} ms   paper's timeline: maximum contact at ~{paper['t_phi_max_ms']} ms")
    if contact is None:
        print(f"  contact time   the drop had not left the wall at the end ({s['sim_time_s'] * 1e3:.1f} ms)")
    else:
        print(f"  contact time   {contact:.2f} ms   paper's timeline: lift-off at ~{paper['contact_time_ms']} ms "
              "(for the experiment's 2.67 mm drop; t ~ d^1.5 gives ~10.9 ms at 2.18 mm)")
    calibration = s["impact"].get("wall_viscosity_calibration")
    if calibration:
        print(f"  nu' = {calibration['nu_wall_m2_per_s']:g} m^2/s is sphdrop's calibrated value; the paper's "
              f"{s['impact']['paper_wall_viscosity_m2_per_s']:g} m^2/s gives phi_max = "
              f"{calibration['phi_max_with_paper_nu_wall']:.3f} on sphdrop's wall")
    rebound = s["impact"].get("rebound")
    if rebound:
        print(f"  rebound        centre of mass rising at {rebound['final_com_vertical_velocity_m_per_s']:.3f} m/s "
              f"(restitution {rebound['restitution']:.2f})")
    print(f"  {s['particles']} particles ({s['fluid_particles']} fluid), {s['steps']} steps, "
          f"{s['wall_time_s']:.1f} s on {s['threads']} threads")
    plots = sorted(f for f in os.listdir(out) if f.endswith(".png"))
    print(f"  plots: {', '.join(os.path.join(out, f) for f in plots)}")
    if os.path.isdir(os.path.join(out, "frames")):
        print(f"  frames: {os.path.join(out, 'frames', 'frames.pvd')} (open in ParaView)")


if __name__ == "__main__":
    main(sys.argv[1])
