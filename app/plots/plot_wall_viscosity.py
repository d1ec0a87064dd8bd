"""PNG of the wall-viscosity study (the paper's Fig. 4): plot_wall_viscosity.py OUT_DIR.

Reads wall_viscosity.csv and summary.json of `sphdrop study wall-viscosity`; writes fig4.png."""
import textwrap

from common import FIGSIZE, out_dir, plt, read_csv, read_json, save

CURVES = [("phi_nu_1e-2", "ν' = 1e-2 m²/s"), ("phi_nu_1e-4", "ν' = 1e-4 m²/s"), ("phi_nu_1e-6", "ν' = 1e-6 m²/s")]


def plot_fig4(folder, curves, verdicts):
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for column, label in CURVES:
        if column in curves:
            ax.plot(curves["t_ms"], curves[column], label=label)
    ax.axhline(1.0, color="k", lw=0.8, ls="--", label="φ = 1")
    ax.set_xlabel("time after first contact t (ms)")
    ax.set_ylabel("spreading ratio φ (–)")
    ax.set_title("Fig. 4: spreading ratio for three wall viscosities")
    ax.legend()
    ax.grid(alpha=0.3)
    # The study's verdicts under the axes, wrapped to the figure width.
    text = "\n".join(textwrap.fill(v, 110, subsequent_indent="    ") for v in verdicts)
    ax.text(0, -0.14, text, transform=ax.transAxes, va="top", fontsize=7, family="monospace")
    save(fig, folder / "fig4.png")


def main():
    folder = out_dir(__doc__)
    curves = read_csv(folder / "wall_viscosity.csv")
    if curves:
        plot_fig4(folder, curves, read_json(folder / "summary.json").get("verdicts", []))


if __name__ == "__main__":
    main()
