#!/usr/bin/python3
"""Where the clumped particles of an impact are: reads VTK frames (frame_every=T) and prints, per
frame, the clumped fraction (a fluid neighbour closer than dx/2), the clumped and the other
particles' mean pressure, density error, height above the wall's top particles and speed, the
clumped pairs' relative velocity, and the fluid's vertical velocity spread layer by layer.

    tools/clump_census.py DX out/impact/frames/frame_00002.vtp [...]

DX is the initial spacing in m. Used for docs/fast-impacts.md; needs python3-vtk9 and numpy."""
import sys

import numpy as np

from vtk_frames import load


def nearest_neighbours(x, chunk=500):
    """Distance to, and index of, each point's nearest other point (brute force, in chunks)."""
    n = len(x)
    distance, partner = np.full(n, np.inf), np.zeros(n, int)
    for start in range(0, n, chunk):
        d2 = ((x[start:start + chunk, None, :] - x[None, :, :]) ** 2).sum(-1)
        d2[np.arange(d2.shape[0]), start + np.arange(d2.shape[0])] = np.inf
        distance[start:start + chunk] = np.sqrt(d2.min(1))
        partner[start:start + chunk] = d2.argmin(1)
    return distance, partner


def census(path, dx):
    f = load(path)
    fluid = f["kind"] == 0
    x, v, p, rho = f["x"][fluid], f["velocity"][fluid], f["pressure"][fluid], f["density"][fluid]
    height = (x[:, -1] - f["x"][f["kind"] == 1][:, -1].max()) / dx
    distance, partner = nearest_neighbours(x)
    clumped = distance < 0.5 * dx
    print(f"{path}: {len(x)} fluid particles, {100 * clumped.mean():.1f}% clumped")
    for name, m in (("clumped", clumped), ("others", ~clumped)):
        if m.any():
            print(f"  {name:8s} p {p[m].mean():8.0f} Pa (p < 0: {100 * (p[m] < 0).mean():3.0f}%), "
                  f"density error {100 * (rho[m] / 1000 - 1).mean():+6.2f}%, height/dx {np.median(height[m]):5.1f}, "
                  f"|v| {np.linalg.norm(v[m], axis=1).mean():.3f} m/s")
    if clumped.any():
        dv = v[clumped] - v[partner[clumped]]
        print(f"  pairs: distance/dx {np.median(distance[clumped]) / dx:.3f}, relative speed "
              f"{np.median(np.linalg.norm(dv, axis=1)):.3f} m/s (vertical {np.median(np.abs(dv[:, -1])):.3f})")
    for lo, hi in ((0, 2.2), (2.2, 3.2), (3.2, 4.2), (4.2, 5.2), (5.2, 7), (7, 10), (10, 1e9)):
        m = (height >= lo) & (height < hi)
        if m.any():
            print(f"  height/dx {lo:4.1f}-{min(hi, 99):4.1f}: {m.sum():5d} particles, v_z mean {v[m, -1].mean():+.3f}, "
                  f"rms {np.sqrt((v[m, -1] ** 2).mean()):.3f} m/s, p {p[m].mean():7.0f} Pa, "
                  f"clumped {100 * clumped[m].mean():4.1f}%")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    for frame in sys.argv[2:]:
        census(frame, float(sys.argv[1]))
