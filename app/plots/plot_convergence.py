#!/usr/bin/python3
"""convergence.png from `sphdrop study convergence`: the error of φ_max against the finest run of
the same kernel, against wall time, log-log, one line per kernel and a panel per dimension.

usage: plot_convergence.py OUT_DIR (reads OUT_DIR/convergence.csv)"""
import numpy as np

from common import out_dir, plt, read_csv, save


def main():
    folder = out_dir(__doc__)
    table = read_csv(folder / "convergence.csv")
    if table is None:
        return
    dims = sorted(set(int(d) for d in table["dim"]))
    fig, axes = plt.subplots(1, len(dims), figsize=(6 * len(dims), 4.5), squeeze=False)
    for ax, dim in zip(axes[0], dims):
        for kernel in sorted(set(table["kernel"])):
            rows = [k for k in range(len(table["dim"])) if int(table["dim"][k]) == dim and table["kernel"][k] == kernel]
            # The finest run is the reference (error 0): it cannot be drawn on a log scale.
            rows = [k for k in rows if table["error_vs_finest"][k] != 0]
            if not rows:
                continue
            wall = table["wall_time_s"][rows]
            error = np.abs(table["error_vs_finest"][rows])
            ax.loglog(wall, error, "o-", label=kernel)
            for k, w, e in zip(rows, wall, error):
                ax.annotate(f"{table['dx_mm'][k]:g} mm", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel("|φ_max / φ_max(finest) − 1|")
        ax.set_title(f"{dim}D impact: error against run time")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    save(fig, folder / "convergence.png")


if __name__ == "__main__":
    main()
