#!/usr/bin/python3
"""granularCollapse2D validation: run-out and final height of each collapsed column against the
planar scaling laws of Lube, Huppert, Sparks & Freundt (2005, Phys. Rev. E 72:041301),
shared/data/validation/granular_column_collapse_scaling_laws.csv:

    (L_inf - L0)/L0 = 1.2 a (a < 2.3), 1.9 a^(2/3) (a > 2.3);  H_inf/L0 = a (a < 1.15), a^0.4.

For each case folder given (a<a>/, written by Allrun) it reads the particles of the last time of
VTK/sph.vtp.series (Debian's VTK 9 Python module of /usr/bin/python3) and measures the deposit as
tests/sph/GranularCollapseCase.H (measure) does: the run-out L_inf is the edge of the furthest
particle of the connected deposit (along the floor, the particles' positions sorted, the first
gap of more than 2 dp ends it: Lube et al. measure L_inf at the front of the continuous deposit,
a particle that slid ahead on its own is not part of it); the furthest particle's edge and the
number of particles beyond the connected deposit are reported beside it; the final height H_inf
is the highest particle's top; and the mean kinetic energy per unit mass at the last two write
times (the deposit at rest).  Writes postProcessing/validation/numbers.dat and
granularCollapse2D.png (the deposits, and run-out and height against the law).  The
Lajeunesse, Monnier & Homsy (2005) glass-bead law is drawn for reference.

Usage: /usr/bin/python3 validation.py [-noPlot] a0.5 a2 a6
"""

import json
import math
import os
import re
import sys

L0 = 0.05  # column width [m] (system/particlesDict)


def fail(message):
    sys.stderr.write("validation.py: " + message + "\n")
    sys.exit(1)


def lubeRunOut(a):
    return 1.2 * a if a < 2.3 else 1.9 * a ** (2.0 / 3.0)


def lubeHeight(a):
    return a if a < 1.15 else a ** 0.4


def lajeunesseRunOut(a):
    return 1.8 * a if a < 3 else 2.3 * a ** (2.0 / 3.0)


def lajeunesseHeight(a):
    return a if a < 0.7 else a ** (1.0 / 3.0)


def entry(path, key):
    with open(path) as f:
        m = re.search(r"^\s*" + key + r"\s+([^;\n]+);?", f.read(), re.M)
    if not m:
        fail("%s: keyword %s not found" % (path, key))
    return m.group(1).strip()


def readParticles(path):
    """x, y and |u|^2 of the fluid (sand) particles of a .vtp file."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    pd = out.GetPointData()
    xyz = vtk_to_numpy(out.GetPoints().GetData())
    kind = vtk_to_numpy(pd.GetArray("type"))
    u = vtk_to_numpy(pd.GetArray("U"))
    keep = kind == 0
    return xyz[keep, 0], xyz[keep, 1], (u[keep, 0] ** 2 + u[keep, 1] ** 2)


def analyse(case):
    a = float(entry(os.path.join(case, "system", "caseParameters"), "aspectRatio"))
    dp = float(entry(os.path.join(case, "system", "sphDict"), "dp"))
    series = os.path.join(case, "VTK", "sph.vtp.series")
    if not os.path.isfile(series):
        fail("%s not found (run Allrun; writeVTK yes in system/sphDict)" % series)
    with open(series) as f:
        files = json.load(f)["files"]
    if len(files) < 2:
        fail("%s: fewer than two write times" % series)
    last = [(float(e["time"]), os.path.join(case, "VTK", e["name"])) for e in files[-2:]]
    kinetic = []
    for t, path in last:
        x, y, u2 = readParticles(path)
        kinetic.append(0.5 * float(u2.mean()))
    body, detached = connectedFront(x, dp)
    runOut = (body + 0.5 * dp - L0) / L0
    furthest = (float(x.max()) + 0.5 * dp - L0) / L0
    height = (float(y.max()) + 0.5 * dp) / L0
    return {"case": case, "a": a, "t": last[-1][0], "runOut": runOut, "furthest": furthest,
            "detached": detached, "height": height, "kinetic": kinetic, "x": x, "y": y, "dp": dp}


def connectedFront(x, dp):
    """The position of the last particle of the connected deposit along the floor (the positions
    sorted, the first gap of more than 2 dp ends it) and the number of particles beyond it: the
    measure of tests/sph/GranularCollapseCase.H (Deposit::bodyRunOut)."""
    xs = sorted(float(v) for v in x)
    k = 0
    while k + 1 < len(xs) and xs[k + 1] - xs[k] <= 2 * dp:
        k += 1
    return xs[k], len(xs) - 1 - k


def main(argv):
    plot = "-noPlot" not in argv
    cases = [c for c in argv if c != "-noPlot"]
    if not cases:
        fail("no case given (usage: validation.py [-noPlot] a0.5 a2 a6)")
    results = sorted((analyse(c) for c in cases), key=lambda r: r["a"])
    os.makedirs(os.path.join("postProcessing", "validation"), exist_ok=True)
    lines = ["# granularCollapse2D: planar collapse against Lube et al. (2005); L0 = %g m" % L0,
             "# runOut: the connected deposit's (L-L0)/L0; furthest: the furthest particle's;"
             " detached: particles beyond the connected deposit",
             "# a  across  t[s]  runOut  law  ratio  furthest  ratio  detached  H/L0  law  ratio"
             "  kineticEnergy[m2/s2](last two writes)"]
    for r in results:
        a = r["a"]
        lines.append("%g %d %.4g %.3f %.3f %.3f %.3f %.3f %d %.3f %.3f %.3f %.2e %.2e" % (
            a, round(L0 / r["dp"]), r["t"], r["runOut"], lubeRunOut(a),
            r["runOut"] / lubeRunOut(a), r["furthest"], r["furthest"] / lubeRunOut(a),
            r["detached"], r["height"], lubeHeight(a), r["height"] / lubeHeight(a),
            r["kinetic"][0], r["kinetic"][1]))
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    with open(os.path.join("postProcessing", "validation", "numbers.dat"), "w") as f:
        f.write(text)
    if not plot:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for r in results:
        axes[0].scatter(r["x"] / L0, r["y"] / L0, s=4,
                        label="a = %g, %d across" % (r["a"], round(L0 / r["dp"])))
    axes[0].set_xlabel("x / L0")
    axes[0].set_ylabel("y / L0")
    axes[0].set_title("deposits at t = 5 sqrt(H0/g)")
    axes[0].set_aspect("equal")
    axes[0].legend(fontsize=8)
    aa = [0.3 + 0.01 * k for k in range(800)]
    axes[1].plot(aa, [lubeRunOut(a) for a in aa], "k-", label="Lube et al. 2005 (sand)")
    axes[1].plot(aa, [1.15 * lubeRunOut(a) for a in aa], "k:", lw=0.8, label="+-15%")
    axes[1].plot(aa, [0.85 * lubeRunOut(a) for a in aa], "k:", lw=0.8)
    axes[1].plot(aa, [lajeunesseRunOut(a) for a in aa], "k--", lw=0.8,
                 label="Lajeunesse et al. 2005 (glass beads)")
    axes[1].plot([r["a"] for r in results], [r["runOut"] for r in results], "ro",
                 label="ScourSPH, phi = 32: connected deposit")
    axes[1].plot([r["a"] for r in results], [r["furthest"] for r in results], "r+",
                 label="ScourSPH: furthest particle")
    axes[1].set_xlabel("a = H0 / L0")
    axes[1].set_ylabel("(L_inf - L0) / L0")
    axes[1].legend(fontsize=8)
    axes[2].plot(aa, [lubeHeight(a) for a in aa], "k-", label="Lube et al. 2005")
    axes[2].plot(aa, [1.15 * lubeHeight(a) for a in aa], "k:", lw=0.8, label="+-15%")
    axes[2].plot(aa, [0.85 * lubeHeight(a) for a in aa], "k:", lw=0.8)
    axes[2].plot(aa, [lajeunesseHeight(a) for a in aa], "k--", lw=0.8,
                 label="Lajeunesse et al. 2005")
    axes[2].plot([r["a"] for r in results], [r["height"] for r in results], "ro",
                 label="ScourSPH")
    axes[2].set_xlabel("a = H0 / L0")
    axes[2].set_ylabel("H_inf / L0")
    axes[2].legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join("postProcessing", "validation", "granularCollapse2D.png")
    fig.savefig(out, dpi=110)
    sys.stdout.write("validation.py: wrote %s\n" % out)


if __name__ == "__main__":
    main(sys.argv[1:])
