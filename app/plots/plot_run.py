"""PNGs of one sphdrop run: plot_run.py OUT_DIR.

Each plot is made only when its input file is in OUT_DIR (see README.md)."""
import math
import re

import numpy as np

from common import FIGSIZE, energy_unit, out_dir, plt, read_csv, read_json, save

# Wang & Niu (2017) timeline of the We = 8.75 impact, ms after first contact.
PAPER_TIMELINE = [(2.0, "spreading ends"), (4.5, "max contact"), (9.5, "recoil ends"), (14.8, "lift-off")]
EXPERIMENT_PHI_MAX = 1.30  # Li (2010), same impact


def plot_phi(folder, phi, summary):
    keep = phi["t_ms"] >= -0.5  # the approach before contact is flat zero
    t = phi["t_ms"][keep]
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.plot(t, phi["phi"][keep], lw=2, label="φ (contact line, sector mean)")
    ax.plot(t, phi["phi_extent"][keep], "--", lw=1, label="φ_extent (outermost contact particle)")
    if "phi_spread" in phi:  # runs before 2026-12-13 lack it
        ax.plot(t, phi["phi_spread"][keep], ":", lw=1.5, label="φ_spread (all fluid, as seen from above)")
    ax.axhline(EXPERIMENT_PHI_MAX, color="k", lw=1, label=f"experiment φ_max ≈ {EXPERIMENT_PHI_MAX:.2f} (Li 2010)")
    if summary.get("t_phi_max_ms") is not None:
        ax.plot(summary["t_phi_max_ms"], summary["phi_max"], "o", color="C3", label="sphdrop φ_max")
    for t_paper, _ in PAPER_TIMELINE:
        ax.axvline(t_paper, color="grey", ls=":", lw=1)
    # The timeline's names go on a top axis, clear of the curves and the legend.
    top = ax.secondary_xaxis("top")
    top.set_xticks([t for t, _ in PAPER_TIMELINE], labels=[f"{n}\n{t:g} ms" for t, n in PAPER_TIMELINE],
                   fontsize=8, color="dimgrey")
    top.set_xlabel("paper's timeline (Wang & Niu 2017)", fontsize=8, color="dimgrey")
    ax.set_xlabel("time after first contact t (ms)")
    ax.set_ylabel("spreading ratio φ = contact diameter / d0 (–)")
    ax.set_ylim(bottom=0)
    ax.set_title(run_title(summary))
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, folder / "phi.png")


def run_title(summary):
    if "phi_max" not in summary:
        return "spreading ratio"
    contact = summary.get("contact_time_ms")
    lift = f"contact time {contact:.1f} ms" if contact is not None else "no lift-off"
    t_max = summary.get("t_phi_max_ms")
    at = f" at {t_max:.2f} ms" if t_max is not None else ""
    return f"{summary.get('scene', '?')} {summary.get('dim', '?')}D: sphdrop φ_max = {summary['phi_max']:.3f}{at}, {lift}"


def plot_energies(folder, table, names, summary, title):
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for name in names:
        if name in table:
            ax.plot(table["t_ms"], table[name], label=name.removesuffix("_J"))
    ax.set_xlabel("time t (ms)")
    ax.set_ylabel(f"energy ({energy_unit(summary)})")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))  # values are ~1e-4
    ax.set_title(title)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, folder / "energy.png")


def read_snapshots(folder):
    """(time in ms, positions) of snapshots/t_XX.XXms.csv, in time order."""
    found = []
    for path in (folder / "snapshots").glob("t_*ms.csv"):
        match = re.fullmatch(r"t_([0-9.]+)ms\.csv", path.name)
        columns = read_csv(path) if match else None
        if columns:
            found.append((float(match.group(1)), columns))
    return sorted(found, key=lambda s: s[0])


def plot_snapshots(folder, snapshots, summary):
    # A 3D drop is shown as a slice |y| < 1.5 spacings: the side view of every particle hides the shape.
    half_slice = 1.5 * summary.get("params", {}).get("dx", 1e-4)
    views = []
    for t, c in snapshots:
        keep = np.abs(c["y_m"]) < half_slice if "y_m" in c else np.ones(len(c["x_m"]), bool)
        views.append((t, 1e3 * c["x_m"][keep], 1e3 * c["z_m"][keep]))
    x_all = np.concatenate([v[1] for v in views])
    z_all = np.concatenate([v[2] for v in views])
    pad = 0.1
    ncols = min(len(views), 3)
    nrows = math.ceil(len(views) / ncols)
    x_lim = (x_all.min() - pad, x_all.max() + pad)
    z_lim = (min(z_all.min(), 0) - pad, z_all.max() + pad)
    # Panels at most 4 in wide; rows as tall as equal-aspect panels need, plus room for the titles.
    width = min(8, 4 * ncols)
    row = width / ncols * (z_lim[1] - z_lim[0]) / (x_lim[1] - x_lim[0]) + 0.6
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, row * nrows), sharex=True, sharey=True, squeeze=False)
    for ax, (t, x, z) in zip(axes.flat, views):
        ax.axhspan(z_lim[0], 0, color="lightgrey")  # the impact scene's wall: z < 0
        ax.scatter(x, z, s=1.5, color="C0", linewidths=0)
        ax.set_title(f"t = {t:g} ms", fontsize=9)
        ax.set_aspect("equal")
    for ax in axes.flat[len(views):]:
        ax.set_visible(False)
    axes[0, 0].set_xlim(*x_lim)
    axes[0, 0].set_ylim(*z_lim)
    for ax in axes[-1, :]:
        ax.set_xlabel("x (mm)")
    for ax in axes[:, 0]:
        ax.set_ylabel("z (mm)")
    what = f"slice |y| < {1e3 * half_slice:.2f} mm" if "y_m" in snapshots[0][1] else "all fluid particles"
    fig.suptitle(f"side view, {what}; wall in grey", fontsize=10)
    save(fig, folder / "snapshots.png")


def plot_stages(folder, stages):
    stages = sorted(stages, key=lambda s: s["seconds"])  # largest at the top of a barh
    names = [s["name"] for s in stages]
    seconds = [s["seconds"] for s in stages]
    fig, ax = plt.subplots(figsize=FIGSIZE)
    bars = ax.barh(names, seconds, color="C0")
    ax.bar_label(bars, labels=[f" {100 * s['share']:.1f} %" for s in stages], fontsize=8)
    ax.set_xlim(right=1.15 * max(seconds))  # room for the labels
    ax.set_xlabel("wall-clock time (s)")
    ax.set_title(f"time per stage, {sum(seconds):.2f} s in all")
    ax.grid(axis="x", alpha=0.3)
    save(fig, folder / "stages.png")


def plot_deformation(folder, d):
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.plot(d["t_ms"], d["deformation"], ".", ms=3, label="sphdrop")
    ax.plot(d["t_ms"], d["fit"], lw=1.5, label="damped cosine fit")
    ax.set_xlabel("time t (ms)")
    ax.set_ylabel("deformation (gyration anisotropy, –)")
    ax.set_title("drop oscillation")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, folder / "deformation.png")


def plot_laplace(folder, d):
    x, jump = d["inverse_radius_per_m"], d["pressure_jump_Pa"]
    line = np.linspace(0, 1.05 * x.max(), 50)
    law = line * np.mean(d["laplace_Pa"] / x)  # Δp = (D−1) σ / R: proportional to 1/R
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.plot(x, jump, "o", label="sphdrop: virial pressure")
    if "local_pressure_jump_Pa" in d:
        ax.plot(x, d["local_pressure_jump_Pa"], "s", mfc="none", color="C2", label="sphdrop: local p − kρ̃²")
    ax.plot(line, law, "k--", lw=1, label="Laplace law (D−1) σ / R")
    if len(x) >= 2:
        slope, intercept = np.polyfit(x, jump, 1)
        ax.plot(line, intercept + slope * line, "C1", lw=1,
                label=f"least squares: Δp = {intercept:.3g} Pa + {slope:.4g} N/m / R")
    ax.set_xlabel("inverse radius 1/R (1/m)")
    ax.set_ylabel("pressure jump Δp (Pa)")
    ax.set_title("Laplace test")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, folder / "laplace.png")


def plot_shape(folder, d):
    fig, (left, right) = plt.subplots(1, 2, figsize=FIGSIZE)
    left.plot(d["t_ms"], d["circularity"])
    left.set_ylabel("circularity r_min / r_max (–)")
    left.set_title("roundness")
    right.plot(d["t_ms"], 1e3 * d["mean_radius_m"], label="mean radius")
    right.plot(d["t_ms"], 1e3 * d["equal_area_radius_m"], "k--", lw=1, label="equal-area radius")
    right.set_ylabel("radius (mm)")
    right.set_title("size")
    right.legend()
    for ax in (left, right):
        ax.set_xlabel("time t (ms)")
        ax.grid(alpha=0.3)
    save(fig, folder / "shape.png")


def plot_dam_break(folder, d):
    """Surge front and column height against Martin & Moyce's front (dam_break_vs_experiment.csv)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=FIGSIZE)
    left.plot(d["T"], d["Z"], lw=2, label="sphdrop")
    experiment = read_csv(folder / "dam_break_vs_experiment.csv")
    if experiment:
        left.plot(experiment["T"], experiment["Z_experiment"], "ks", ms=4, label="Martin & Moyce (1952), n² = 2")
    left.set_xlabel("T = t √(2g/a)")
    left.set_ylabel("surge front Z = x / a")
    left.set_xlim(0, 3.5)
    left.legend(fontsize=8)
    right.plot(d["T"], d["H_over_2a"], lw=2, label="sphdrop")
    right.set_xlabel("T = t √(2g/a)")
    right.set_ylabel("column height at the wall H / 2a")
    right.set_xlim(0, 3.5)
    right.legend(fontsize=8)
    for ax in (left, right):
        ax.grid(alpha=0.3)
    save(fig, folder / "dam_break.png")


def main():
    folder = out_dir(__doc__)
    summary = read_json(folder / "summary.json")
    phi = read_csv(folder / "phi.csv")
    if phi:
        plot_phi(folder, phi, summary)
        plot_energies(folder, phi, ["kinetic_J", "noise_J", "surface_J", "internal_J", "gravity_J", "dissipated_J"],
                      summary, "energy budget of the impact (t after first contact)")
    else:
        energy = read_csv(folder / "energy.csv")
        if energy:
            plot_energies(folder, energy, ["kinetic_J", "internal_J", "cohesion_J", "gravity_J", "total_J"],
                          summary, f"energy of the {summary.get('scene', '')} run")
    snapshots = read_snapshots(folder)
    if snapshots:
        plot_snapshots(folder, snapshots, summary)
    stages = read_json(folder / "stages.json").get("stages")
    if stages:
        plot_stages(folder, stages)
    for name, plot in [("deformation", plot_deformation), ("laplace", plot_laplace), ("shape", plot_shape),
                       ("dam_break", plot_dam_break)]:
        table = read_csv(folder / f"{name}.csv")
        if table:
            plot(folder, table)


if __name__ == "__main__":
    main()
