#!/usr/bin/python3
"""Draws the README picture from the damBreak tutorial's VTK output.

Usage (after tutorials/Allrun):  /usr/bin/python3 docs/images/makeDamBreakPicture.py
Needs Debian's python3-vtk9 (comes with libvtk9-dev) and python3-matplotlib; /usr/bin/python3,
not a pyenv python, which cannot import vtk.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
case = os.path.join(root, "tutorials", "damBreak")
series = json.load(open(os.path.join(case, "VTK", "sph.vtp.series")))
wanted = [0.0, 0.2, 0.4, 0.6]

fig, axes = plt.subplots(1, len(wanted), figsize=(4 * len(wanted), 4.2), constrained_layout=True)
for ax, t in zip(axes, wanted):
    entry = min(series["files"], key=lambda f: abs(f["time"] - t))
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(case, "VTK", entry["name"]))
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData())
    speed = np.linalg.norm(vtk_to_numpy(data.GetPointData().GetArray("U")), axis=1)
    kind = vtk_to_numpy(data.GetPointData().GetArray("type"))
    fluid = kind == 0
    ax.scatter(points[~fluid, 0], points[~fluid, 1], s=1.5, c="0.55", marker="s", linewidths=0)
    sc = ax.scatter(points[fluid, 0], points[fluid, 1], s=2.5, c=speed[fluid], cmap="viridis",
                    vmin=0, vmax=2.5, linewidths=0)
    ax.set_title("t = %.2f s" % entry["time"])
    ax.set_aspect("equal")
    ax.set_xlim(-0.02, 0.604)
    ax.set_ylim(-0.02, 0.604)
    ax.set_xticks([])
    ax.set_yticks([])
fig.colorbar(sc, ax=axes, shrink=0.8, label="|U| (m/s)")
fig.suptitle("ScourSPH: OpenFOAM's damBreak tutorial case (blockMeshDict + setFieldsDict), SPH, dp = 5 mm")
out = os.path.join(root, "docs", "images", "damBreak.png")
fig.savefig(out, dpi=90)
print("wrote", out)
