#!/usr/bin/python3
"""granularCollapse3D validation: run-out and final height of each collapsed axisymmetric column
against the laws of Lube, Huppert, Sparks & Hallworth (2004, J. Fluid Mech. 508:175-199), rows
"axisymmetric,Lube2004" of shared/data/validation/granular_column_collapse_scaling_laws.csv:

    (R_inf - R0)/R0 = 1.24 a (a < 1.7), 1.6 a^(1/2) (a > 1.7);
    H_inf/R0 = a (a < 0.74: the top of the column is undisturbed), 0.88 a^(1/6) (a > 0.74).

The file marks the height law (and the 1.7 and 0.74 thresholds) as recalled, not checked against
the paper; the run-out coefficients are from secondary sources.  The glass-bead law of
Lajeunesse, Mangeney-Castelnau & Vilotte (2004) is drawn for reference.

For each case folder given (a<a>/, written by Allrun) it reads the sand particles of the last
time of VTK/sph.vtp.series (VTK's Python module of /usr/bin/python3; scourSphFoam writes them
with writeVTK yes; a build without VTK writes none: convert the time directories with foamToVTK
elsewhere): the run-out R_inf is the median over 16 azimuthal sectors of the outermost particle's
edge (r + dp/2; one particle thrown ahead does not move it), the final height H_inf the highest
particle's top (z + dp/2) within R0/2 of the axis; and the mean kinetic energy per unit mass at
the last two write times (the deposit at rest) and the sand mass at the first and the last.
Writes postProcessing/validation/numbers.dat and granularCollapse3D.png (the azimuthally
averaged deposit profiles, and run-out and height against the laws).

Usage: /usr/bin/python3 validate.py [-noPlot] a0.5 a1 a2
"""

import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation  # noqa: E402  (tutorials/sphValidation.py)

import numpy as np  # noqa: E402

SECTORS = 16


def fail(message):
    sys.stderr.write("validate.py: " + message + "\n")
    sys.exit(1)


def lubeRunOut(a):
    return 1.24 * a if a < 1.7 else 1.6 * math.sqrt(a)


def lubeHeight(a):
    return a if a < 0.74 else 0.88 * a ** (1.0 / 6.0)


def lajeunesseRunOut(a):
    return 1.35 * a if a < 0.74 else 2.0 * math.sqrt(a)


def lajeunesseHeight(a):
    return a if a < 0.74 else 0.74


def entry(path, key):
    with open(path) as f:
        m = re.search(r"^\s*" + key + r"\s+([^;\n]+);", f.read(), re.M)
    if not m:
        fail("%s: keyword %s not found" % (path, key))
    return float(m.group(1).strip())


def sand(path):
    """Positions, |U|^2 and masses of the fluid (sand) particles of a .vtp file."""
    c = sphValidation.read_cloud(path)
    keep = sphValidation.fluid(c)
    u = c["U"][keep]
    return c["x"][keep], (u ** 2).sum(axis=1), c["mass"][keep]


def analyse(case):
    column = os.path.join(case, "system", "column")
    a, R0, dp = entry(column, "aspectRatio"), entry(column, "R0"), entry(column, "dp")
    try:
        series = sphValidation.read_series(case)
    except OSError:
        fail("%s/VTK/sph.vtp.series not found (run Allrun with a VTK build)" % case)
    if len(series) < 3:
        fail("%s: fewer than three write times" % case)
    x0, _, m0 = sand(series[0][1])
    kinetic = []
    for _, path in series[-2:]:
        x, u2, m = sand(path)
        kinetic.append(0.5 * float(u2.mean()))
    r = np.hypot(x[:, 0], x[:, 1])
    sector = np.floor((np.arctan2(x[:, 1], x[:, 0]) + math.pi) / (2 * math.pi) * SECTORS)
    sector = np.clip(sector.astype(int), 0, SECTORS - 1)
    edges = [float(r[sector == k].max()) + 0.5 * dp for k in range(SECTORS) if (sector == k).any()]
    runOut = (float(np.median(edges)) - R0) / R0
    central = r < 0.5 * R0
    height = (float(x[central, 2].max()) + 0.5 * dp) / R0 if central.any() else 0.0
    # The azimuthally averaged profile: the top of the highest particle in rings of width dp.
    rings = np.floor(r / dp).astype(int)
    profile = [((k + 0.5) * dp / R0, (float(x[rings == k, 2].max()) + 0.5 * dp) / R0)
               for k in range(int(rings.max()) + 1) if (rings == k).any()]
    return {"case": case, "a": a, "t": series[-1][0], "runOut": runOut, "height": height,
            "kinetic": kinetic, "mass": (float(m0.sum()), float(m.sum())),
            "count": (len(m0), len(m)), "spread": (min(edges) - R0) / R0,
            "maxRunOut": (float(r.max()) + 0.5 * dp - R0) / R0, "profile": profile, "dp": dp}


def main(argv):
    plot = "-noPlot" not in argv
    cases = [c for c in argv if c != "-noPlot"]
    if not cases:
        fail("no case given (usage: validate.py [-noPlot] a0.5 a1 a2)")
    results = sorted((analyse(c) for c in cases), key=lambda r: r["a"])
    os.makedirs(os.path.join("postProcessing", "validation"), exist_ok=True)
    lines = ["# granularCollapse3D: axisymmetric collapse against Lube et al. (2004); R0 = 0.1 m",
             "# a  dp[m]  t[s]  runOut=(R-R0)/R0  law  ratio  [min over sectors, outermost]"
             "  H/R0  law  ratio  kineticEnergy[m2/s2](last two writes)  sandMass[kg](first last)"]
    for r in results:
        a = r["a"]
        lines.append("%g %g %.4g %.3f %.3f %.2f [%.3f %.3f] %.3f %.3f %.2f %.2e %.2e %.6g %.6g" % (
            a, r["dp"], r["t"], r["runOut"], lubeRunOut(a), r["runOut"] / lubeRunOut(a),
            r["spread"], r["maxRunOut"], r["height"], lubeHeight(a), r["height"] / lubeHeight(a),
            r["kinetic"][0], r["kinetic"][1], r["mass"][0], r["mass"][1]))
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
        rr, hh = zip(*r["profile"])
        axes[0].step(rr, hh, where="mid", label="a = %g" % r["a"])
        axes[0].plot([0, 1, 1], [r["a"], r["a"], 0], "k:", lw=0.6)
    axes[0].set_xlabel("r / R0")
    axes[0].set_ylabel("z / R0")
    axes[0].set_title("deposits at 5 sqrt(H0/g) (dotted: the columns)")
    axes[0].legend(fontsize=8)
    aa = [0.2 + 0.01 * k for k in range(400)]
    axes[1].plot(aa, [lubeRunOut(a) for a in aa], "k-", label="Lube et al. 2004")
    axes[1].plot(aa, [lajeunesseRunOut(a) for a in aa], "k--", lw=0.8,
                 label="Lajeunesse et al. 2004 (glass beads)")
    axes[1].errorbar([r["a"] for r in results], [r["runOut"] for r in results],
                     yerr=[[r["runOut"] - r["spread"] for r in results],
                           [r["maxRunOut"] - r["runOut"] for r in results]],
                     fmt="ro", capsize=3, label="ScourSPH (bars: sectors' min, outermost)")
    axes[1].set_xlabel("a = H0 / R0")
    axes[1].set_ylabel("(R_inf - R0) / R0")
    axes[1].legend(fontsize=8)
    axes[2].plot(aa, [lubeHeight(a) for a in aa], "k-", label="Lube et al. 2004")
    axes[2].plot(aa, [lajeunesseHeight(a) for a in aa], "k--", lw=0.8,
                 label="Lajeunesse et al. 2004")
    axes[2].plot([r["a"] for r in results], [r["height"] for r in results], "ro",
                 label="ScourSPH")
    axes[2].set_xlabel("a = H0 / R0")
    axes[2].set_ylabel("H_inf / R0")
    axes[2].legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join("postProcessing", "validation", "granularCollapse3D.png")
    fig.savefig(out, dpi=110)
    sys.stdout.write("validate.py: wrote %s\n" % out)


if __name__ == "__main__":
    main(sys.argv[1:])
