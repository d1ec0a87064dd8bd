"""Helpers shared by the plot scripts: the OUT_DIR argument, reading CSV/JSON, saving PNGs."""
import argparse
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display on build machines
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FIGSIZE = (8, 5)
DPI = 120


def out_dir(description):
    """The folder named on the command line; exits 2 when it is not a folder."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("out_dir", type=Path, help="output folder of an sphdrop run or study")
    folder = parser.parse_args().out_dir
    if not folder.is_dir():
        print(f"error: {folder} is not a folder", file=sys.stderr)
        sys.exit(2)
    return folder


def read_csv(path):
    """Columns by header name (float arrays; text columns stay lists of str).

    None when the file is absent or holds no rows, so the caller can skip that plot."""
    if not path.is_file():
        return None
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    if len(rows) < 2:
        return None
    columns = {}
    for k, name in enumerate(rows[0]):
        values = [r[k] for r in rows[1:]]
        try:
            columns[name] = np.array(values, dtype=float)
        except ValueError:
            columns[name] = values
    return columns


def read_json(path):
    """The parsed file, or {} when it is absent (every key is then treated as missing)."""
    if not path.is_file():
        return {}
    with open(path) as f:
        return json.load(f)


def energy_unit(summary):
    """2D runs store energies per unit depth."""
    return "J/m" if summary.get("dim") == 2 else "J"


def save(fig, path):
    fig.tight_layout()
    # bbox "tight" keeps text placed outside the axes (verdicts, labels) in the image.
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    print(path)
