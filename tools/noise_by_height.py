#!/usr/bin/python3
"""Where an impact's particle-scale velocity noise sits: reads VTK frames (frame_every=T) and
prints, per frame and per band of height above the wall's top particles (in dx), the number of
fluid particles, the band's share of the fluid's noise, the vertical part of it, the rms noise
speed and the mean speed along the wall; then the same shares for the spreading sheet (where the
fluid column, in rings of dx about the vertical axis through the origin, is under SHEET dx
high), the body's lowest SHEET − 1 dx and the body above. The noise is engine::velocity_noise's
beyond_linear: v_i minus the value at x_i of the m W-weighted least-squares linear fit to the
velocities of i and its fluid neighbours, W the cubic B-spline of support SUPPORT (the pressure
kernel's, 2h for the modified quintic). Percentages of the fluid's kinetic energy in the frame.

    tools/noise_by_height.py DX SUPPORT out/impact/frames/frame_00013.vtp [...]

DX and SUPPORT in m; SHEET = 6. Used for docs/fast-impacts.md; needs python3-vtk9 and numpy."""
import sys

import numpy as np

from vtk_frames import load

FLUID = 0  # engine::Kind::Fluid
SHEET = 6  # dx: a column lower than this is the spreading sheet


def cubic_spline(q):
    """The cubic B-spline's shape, support q < 2 (its normalisation cancels in the fit)."""
    return np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))


def noise_beyond_linear(x, v, support, chunk=400):
    """Each particle's velocity minus the weighted linear fit at its position (one row each)."""
    h = 0.5 * support
    residual = np.zeros_like(v)
    for start in range(0, len(x), chunk):
        d = (x[None, :, :] - x[start:start + chunk, None, :]) / h  # (chunk, n, 3)
        w = cubic_spline(np.sqrt((d**2).sum(-1)))
        for k in range(d.shape[0]):
            near = w[k] > 0
            basis = np.c_[np.ones(near.sum()), d[k, near]] * np.sqrt(w[k, near])[:, None]
            fit, *_ = np.linalg.lstsq(basis, v[near] * np.sqrt(w[k, near])[:, None], rcond=None)
            residual[start + k] = v[start + k] - fit[0]
    return residual


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    dx, support = float(sys.argv[1]), float(sys.argv[2])
    for path in sys.argv[3:]:
        f = load(path)
        fluid = f["kind"] == FLUID
        wall_top = f["x"][~fluid, 2].max()
        x, v = f["x"][fluid], f["velocity"][fluid]
        noise = 0.5 * noise_beyond_linear(x, v, support) ** 2  # per particle and component, per unit mass
        kinetic = 0.5 * (v**2).sum()
        height = (x[:, 2] - wall_top) / dx
        print(f"{path}: {len(x)} fluid particles, noise beyond the linear fit {100 * noise.sum() / kinetic:.2f}% "
              f"of the kinetic energy")
        print("  height/dx  particles  share of noise  vertical part  rms noise (m/s)  mean speed along the wall (m/s)")
        for band in range(int(height.min()), int(height.max()) + 1):
            s = (height >= band) & (height < band + 1)
            if not s.any():
                continue
            band_noise = noise[s].sum()
            print(f"  [{band:2d},{band + 1:2d})  {s.sum():9d}  {band_noise / noise.sum():14.3f}  "
                  f"{noise[s][:, 2].sum() / band_noise:13.2f}  {np.sqrt(2 * noise[s].sum(1).mean()):15.3f}  "
                  f"{np.hypot(v[s, 0], v[s, 1]).mean():.3f}")
        ring = np.floor(np.hypot(x[:, 0], x[:, 1]) / dx).astype(int)
        column = np.zeros(ring.max() + 1)
        np.maximum.at(column, ring, height)
        sheet = column[ring] < SHEET
        regions = {"sheet": sheet, f"body, lowest {SHEET - 1} dx": ~sheet & (height < SHEET - 1),
                   "body above": ~sheet & (height >= SHEET - 1)}
        print("  region             particles  share of noise  noise / kinetic there")
        for name, s in regions.items():
            print(f"  {name:18s} {s.sum():9d}  {noise[s].sum() / noise.sum():14.3f}  "
                  f"{100 * noise[s].sum() / max(0.5 * (v[s] ** 2).sum(), 1e-300):20.1f}%")


if __name__ == "__main__":
    main()
