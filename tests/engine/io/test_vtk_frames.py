#!/usr/bin/python3
"""Reads a run's VTK frames back with VTK's own XML reader (Debian's python3-vtk9), not with the
code that wrote them: every frame listed in frames.pvd must load, hold every particle as a vertex,
and carry velocity (3 components), pressure, density, tension_density, kind and id.

usage: test_vtk_frames.py SPHDROP_BINARY"""
import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def main(binary):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        subprocess.run([binary, "run", "still-drop", "--dim", "3", "--quiet", "--out", out,
                        "--set", "t_end=2e-4", "--set", "frame_every=1e-4",
                        "--set", "tension_diagnostics=true"], check=True)
        particles = json.load(open(os.path.join(out, "summary.json")))["particles"]
        pvd = ET.parse(os.path.join(out, "frames", "frames.pvd")).getroot()
        datasets = pvd.findall("./Collection/DataSet")
        assert len(datasets) == 3, f"expected frames at 0, 1e-4, 2e-4 s, got {len(datasets)}"
        times = [float(d.get("timestep")) for d in datasets]
        assert times == sorted(times) and abs(times[-1] - 2e-4) < 2e-5, times
        for d in datasets:
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(out, "frames", d.get("file")))
            reader.Update()
            poly = reader.GetOutput()
            assert poly.GetNumberOfPoints() == particles, (poly.GetNumberOfPoints(), particles)
            assert poly.GetNumberOfVerts() == particles
            data = poly.GetPointData()
            for name, components in [("velocity", 3), ("pressure", 1), ("density", 1),
                                     ("tension_density", 1), ("kind", 1), ("id", 1)]:
                array = data.GetArray(name)
                assert array is not None, f"{name} missing"
                assert array.GetNumberOfComponents() == components, name
            ids = sorted(vtk_to_numpy(data.GetArray("id")).tolist())
            assert ids == list(range(particles)), "ids are not 0..n-1"
            density = vtk_to_numpy(data.GetArray("density"))
            assert 900 < density.min() and density.max() < 1100, (density.min(), density.max())
        # The last frame has pressure and tension density from a step: not all zero.
        assert abs(vtk_to_numpy(data.GetArray("tension_density"))).max() > 0
    print("ok: frames read back with", vtk.vtkVersion.GetVTKVersion())


if __name__ == "__main__":
    main(sys.argv[1])
