"""PNGs of the Table 1 study: plot_table1.py OUT_DIR.

Reads table1.csv and summary.json of `sphdrop sweep table1`; writes table1.png and fig5.png."""
import numpy as np

from common import FIGSIZE, out_dir, plt, read_csv, read_json, save

V0_RANGE = (0.45, 1.0)  # m/s, the span of the paper's Fig. 5


def reached(t):
    """Rows whose calibration reached the experiment (the others' ν' is where φ_max was largest)."""
    return np.array([not v.startswith("not reachable") for v in t["verdict"]])


def plot_phi_max(folder, t):
    fig, ax = plt.subplots(figsize=FIGSIZE)
    series = [("phi_max_experiment", "experiment (Li 2010)", "ko"),
              ("phi_max_paper", "paper's SPH (Wang & Niu 2017)", "s"),
              ("phi_max_sphdrop_paper_nu", "sphdrop, paper's ν'", "^"),
              ("phi_max_sphdrop_calibrated", "sphdrop, calibrated ν'", "D")]
    for column, label, style in series:
        ax.plot(t["We"], t[column], style, ms=7, mfc="none", mew=1.5, label=label)
    short = ~reached(t)
    if short.any():  # the calibrated marker there is the largest φ_max over ν', not a match
        ax.plot(t["We"][short], t["phi_max_sphdrop_calibrated"][short], "x", color="C3", ms=9,
                label="not reachable: the largest φ_max over ν'")
    ax.set_xlabel("Weber number We = ρ v0² d0 / σ (–)")
    ax.set_ylabel("maximum spreading ratio φ_max (–)")
    ax.set_title("Table 1: maximum spreading ratio")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, folder / "table1.png")


def parabola_label(name, fit):
    return f"{name}: {fit['a']:.3g} {fit['b']:+.3g} v0 {fit['c']:+.3g} v0², R² = {fit['r_squared']:.3f}"


def plot_fig5(folder, t, summary):
    v = np.linspace(*V0_RANGE, 100)
    fig, ax = plt.subplots(figsize=FIGSIZE)
    curves = [("nu_wall_paper", "fig5_parabola_paper", "paper", "C0", "s"),
              ("nu_wall_calibrated", "fig5_parabola", "sphdrop calibrated", "C1", "D")]
    ok = reached(t)
    for column, key, name, color, marker in curves:
        keep = ok if column == "nu_wall_calibrated" else np.ones_like(ok)
        ax.plot(t["v0_m_per_s"][keep], t[column][keep], marker, color=color, ms=7, ls="none", label=f"{name} ν'")
        fit = summary.get(key)
        if fit:
            ax.plot(v, fit["a"] + fit["b"] * v + fit["c"] * v**2, color=color, lw=1, label=parabola_label(name, fit))
    for v0 in t["v0_m_per_s"][~ok]:
        ax.axvline(v0, color="C1", ls=":", lw=1)
    if (~ok).any():
        ax.plot([], [], color="C1", ls=":", lw=1, label="sphdrop: no ν' reaches the experiment")
    ax.set_xlim(*V0_RANGE)
    ax.set_xlabel("impact speed v0 (m/s)")
    ax.set_ylabel("wall viscosity ν' (m²/s)")
    ax.set_title("Fig. 5: wall viscosity that reproduces the experiment's φ_max")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, folder / "fig5.png")


def main():
    folder = out_dir(__doc__)
    table = read_csv(folder / "table1.csv")
    if table:
        plot_phi_max(folder, table)
        plot_fig5(folder, table, read_json(folder / "summary.json"))


if __name__ == "__main__":
    main()
