#!/usr/bin/python3
"""soilCollapse validation: the final profile and the failure surface of the aluminium-bar column.

Reads the particles of VTK/sph.vtp.series (scourSphFoam's writeVTK; Debian's VTK 9 Python module
of /usr/bin/python3) and postProcessing/sphBedProfile/<t>/floor_*.csv (sphBedProfile: the top of
the material every 2.5 mm), and prints and writes (postProcessing/validation/numbers.dat):

  * the run-out L_inf (the foremost particle's edge) and the final height H_inf (the material's
    top at the wall), against the planar collapse laws of Lube et al. (2005) for the aspect
    ratio a = H0/L0 = 0.5: (L_inf - L0)/L0 = 1.2 a, H_inf = H0 (a < 1.15)
    (data/validation/granular_column_collapse_scaling_laws.csv);
  * the slope of the deposit's face (a line fitted to the profile between 20 % and 80 % of
    H_inf) against the friction angle phi = 19.8 degrees;
  * the failure surface: the boundary of the material that has not moved (displacement below
    the 1.5 mm grain size, the definition of Ghaitanellis et al. 2018 for Bui's experiment), a
    line fitted to the foremost unmoved particle of each initial row, its angle against the
    Rankine active wedge, 45 + phi/2 = 54.9 degrees from the horizontal, through the toe;
  * the kinetic energy at the last write times (the deposit at rest).

Bui et al.'s (2008) measured final surface and failure line are figures only (data/validation/
README.md); this script does not compare against them.  Plot: postProcessing/validation/
soilCollapse.png (the particles at the end, unmoved ones grey, and the profiles at 0, 0.1, 0.25,
0.5 s and the end).

Usage: /usr/bin/python3 validation.py [-case DIR] [-noPlot]
"""

import json
import math
import os
import sys

L0, H0, PHI = 0.2, 0.1, 19.8  # column length and height [m], friction angle [deg]
GRAIN = 0.0015  # grain size: the displacement of an unmoved particle is below it [m]


def fail(message):
    sys.stderr.write("validation.py: " + message + "\n")
    sys.exit(1)


def readSeries(case):
    path = os.path.join(case, "VTK", "sph.vtp.series")
    if not os.path.isfile(path):
        fail("%s not found (writeVTK yes in system/sphDict)" % path)
    with open(path) as f:
        files = json.load(f)["files"]
    return [(float(e["time"]), os.path.join(case, "VTK", e["name"])) for e in files]


def readParticles(path):
    """{origId: (x, y, u^2 + v^2)} of the fluid particles of a .vtp file."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    out = r.GetOutput()
    pd = out.GetPointData()
    xyz = vtk_to_numpy(out.GetPoints().GetData())
    kind = vtk_to_numpy(pd.GetArray("type"))
    ids = vtk_to_numpy(pd.GetArray("origId"))
    u = vtk_to_numpy(pd.GetArray("U"))
    return {int(ids[i]): (float(xyz[i][0]), float(xyz[i][1]), float(u[i][0] ** 2 + u[i][1] ** 2))
            for i in range(len(ids)) if kind[i] == 0}


def readProfile(case, t):
    path = os.path.join(case, "postProcessing", "sphBedProfile", "%g" % t,
                        "floor_bedElevation_waterDepth_waterSurface.csv")
    if not os.path.isfile(path):
        fail("%s not found (run sphBedProfile)" % path)
    xs, ys = [], []
    with open(path) as f:
        header = f.readline().strip().split(",")
        ix, ib = header.index("x"), header.index("bedElevation")
        for line in f:
            if line.strip():
                v = line.split(",")
                xs.append(float(v[ix]))
                ys.append(float(v[ib]))
    return xs, ys


def fitLine(points):
    """Least-squares y = a + b x."""
    n = len(points)
    mx = sum(p[0] for p in points) / n
    my = sum(p[1] for p in points) / n
    sxx = sum((p[0] - mx) ** 2 for p in points)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in points)
    b = sxy / sxx
    return my - b * mx, b


def main(argv):
    case, plot = ".", True
    i = 1
    while i < len(argv):
        if argv[i] == "-case" and i + 1 < len(argv):
            case = argv[i + 1]
            i += 1
        elif argv[i] == "-noPlot":
            plot = False
        else:
            fail("unknown argument %s (usage: validation.py [-case DIR] [-noPlot])" % argv[i])
        i += 1
    series = readSeries(case)
    t0, f0 = series[0]
    tEnd, fEnd = series[-1]
    start = readParticles(f0)
    end = readParticles(fEnd)
    ys0 = sorted(set(round(p[1], 6) for p in start.values()))
    dp = ys0[1] - ys0[0]
    mass = 2650 * dp * dp  # per unit depth; only for the kinetic energy's scale

    # Run-out and final height.
    runOut = max(p[0] for p in end.values()) + 0.5 * dp
    px, py = readProfile(case, tEnd)
    height = max(py)
    # The face: the profile between 20 % and 80 % of the final height, beyond the plateau.
    face = [(x, y) for x, y in zip(px, py) if 0.2 * height < y < 0.8 * height]
    slope = -fitLine(face)[1] if len(face) > 2 else float("nan")
    faceAngle = math.degrees(math.atan(slope))

    # Failure surface: per initial row, the foremost particle that has not moved.
    unmoved = {k for k, p in start.items()
               if k in end and math.hypot(end[k][0] - p[0], end[k][1] - p[1]) < GRAIN}
    boundary = []
    for y in ys0:
        row = [start[k][0] for k in unmoved if abs(start[k][1] - y) < 0.25 * dp]
        if row:
            boundary.append((max(row) + 0.5 * dp, y))
    # The line through the rows that have an unmoved part and a moved part (the rows near the
    # floor may hold still all the way to the toe; the top rows may have moved entirely).
    inner = [(x, y) for x, y in boundary if x < L0 - 0.5 * dp]
    if len(inner) > 2:
        a, b = fitLine([(y, x) for x, y in inner])  # x = a + b y: rows are exact in y
        failureAngle = math.degrees(math.atan2(1.0, -b)) if b < 0 else 90.0
        failureToe = a  # x of the line at the floor
        failureTop = a + b * H0  # x of the line at the top of the column
    else:
        failureAngle = failureToe = failureTop = float("nan")
    rankine = 45 + PHI / 2

    # Kinetic energy at the last write times.
    energies = []
    for t, f in series[-4:]:
        ps = readParticles(f)
        energies.append((t, 0.5 * mass * sum(p[2] for p in ps.values())))
    peak = max(0.5 * mass * sum(p[2] for p in readParticles(f).values()) for _, f in series)

    a = H0 / L0
    lines = [
        "# soilCollapse (Bui et al. 2008 column, L0 = %.3g m, H0 = %.3g m, phi = %.3g deg), "
        "dp = %.4g m, t = %g s" % (L0, H0, PHI, dp, tEnd),
        "runOut %.4f m; (L_inf - L0)/L0 = %.3f (Lube et al. 2005: 1.2 a = %.3f)"
        % (runOut, (runOut - L0) / L0, 1.2 * a),
        "finalHeight %.4f m; H_inf/H0 = %.3f (Lube et al. 2005: 1 for a < 1.15)"
        % (height, height / H0),
        "faceAngle %.2f deg (friction angle %.1f deg)" % (faceAngle, PHI),
        "failureAngle %.2f deg from the horizontal (Rankine active 45 + phi/2 = %.2f deg); "
        "the line at the floor x = %.4f m, at y = H0 x = %.4f m (Rankine: %.4f m, %.4f m)"
        % (failureAngle, rankine, failureToe, failureTop, L0,
           L0 - H0 / math.tan(math.radians(rankine))),
        "unmoved %d of %d particles (displacement < %.4g m)" % (len(unmoved), len(start), GRAIN),
        "kineticEnergy " + " ".join("t=%g:%.3e" % e for e in energies)
        + " J/m (peak %.3e J/m)" % peak,
    ]
    out = os.path.join(case, "postProcessing", "validation")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "numbers.dat"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(9, 3.4))
        moved = [end[k] for k in end if k not in unmoved]
        still = [end[k] for k in end if k in unmoved]
        ax.scatter([p[0] for p in moved], [p[1] for p in moved], s=4, color="#c8a060",
                   label="moved (> 1.5 mm)")
        ax.scatter([p[0] for p in still], [p[1] for p in still], s=4, color="0.55",
                   label="not moved")
        for t, style in ((0.1, ":"), (0.25, "-."), (0.5, "--")):
            if os.path.isdir(os.path.join(case, "postProcessing", "sphBedProfile", "%g" % t)):
                x, y = readProfile(case, t)
                ax.plot(x, y, color="tab:blue", lw=0.9, ls=style, label="surface, t = %g s" % t)
        ax.plot(px, py, color="tab:blue", lw=1.6, label="surface, t = %g s" % tEnd)
        ax.plot([0, L0, L0], [H0, H0, 0], color="k", lw=0.8, ls=":", label="initial column")
        yr = [0, H0]
        ax.plot([L0 - y / math.tan(math.radians(rankine)) for y in yr], yr, color="tab:red",
                lw=1, ls="--", label="Rankine wedge %.1f deg" % rankine)
        if not math.isnan(failureAngle):
            ax.plot([failureToe, failureTop], yr, color="k", lw=1.2,
                    label="failure line %.1f deg" % failureAngle)
        ax.set_xlim(0, 0.45)
        ax.set_ylim(0, 0.12)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.legend(fontsize=6.5, loc="upper right", ncol=2)
        ax.set_title("Soil collapse (Bui et al. 2008 aluminium-bar column, phi = 19.8 deg), "
                     "t = %g s" % tEnd, fontsize=9)
        fig.tight_layout()
        png = os.path.join(out, "soilCollapse.png")
        fig.savefig(png, dpi=130)
        print("soilCollapse: plot %s" % os.path.abspath(png))


if __name__ == "__main__":
    main(sys.argv)
