#!/usr/bin/python3
"""erodibleDamBreak2D validation: the water and bed interfaces at t = 0.25, 0.5, 0.75 and 1 s.

Reads (paths relative to the case folder):
  postProcessing/sphBedProfile/<t>/flume_bedElevation_waterDepth_waterSurface.csv   SPH (sphBedProfile)
  interFoam/postProcessing/foamInterfaceHeight/0/height.dat                         interFoam over the
                                                                                    fixed bed (hB = depth)
and, when its twin has run (multiphaseInterFoam/Allrun; ./Allrun runs it unless -noMultiphase),
  multiphaseInterFoam/postProcessing/foamInterfaceHeight{Sediment,Water}/0/height.dat
                                                                        the viscoplastic twin
and evaluates Ritter's (1892) dry-bed dam-break solution over a fixed, frictionless bed
(the formula of data/validation/ritter_1892_dry_dambreak_selfsimilar.csv).

Writes postProcessing/validation/interfaces.png (one panel per time, like the seed slides'
"comparison of liquid-sediment profiles") and postProcessing/validation/numbers.dat, and prints
the numbers: RMS differences of the water surface against interFoam and Ritter, front positions,
the scour at the gate, and the water and sand volumes of the profiles against those at t = 0
(postProcessing/sphBedProfile/0).

Spinewine & Zech's (2007) measured profiles are not available as numbers (data/validation/
README.md); given a digitised file with -measured FILE (CSV, '#' comments, header
t,x,waterSurface,bed in s and m, the initial bed surface at y = 0, the gate at x = 0) they are
drawn as markers and the RMS of the SPH interfaces against them is printed as well.

Usage: /usr/bin/python3 validation.py [-case DIR] [-measured FILE] [-noInterFoam] [-noPlot]
(-noInterFoam: without the twin, the SPH interfaces against Ritter only)
"""

import math
import os
import sys

TIMES = (0.25, 0.5, 0.75, 1.0)
H0 = 0.35  # initial water depth above the bed surface [m]
BED = 0.1  # initial bed thickness [m]
G = 9.81
DRY = 0.005  # depth below which a column counts as dry for the front position [m]


def fail(message):
    sys.stderr.write("validation.py: " + message + "\n")
    sys.exit(1)


def timeName(t):
    return "%g" % t


def readSph(case, t):
    """x, bed elevation, water depth, water surface along the flume at time t."""
    path = os.path.join(case, "postProcessing", "sphBedProfile", timeName(t),
                        "flume_bedElevation_waterDepth_waterSurface.csv")
    if not os.path.isfile(path):
        fail("%s not found (run sphBedProfile)" % path)
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line in f:
            if line.strip():
                rows.append([float(v) for v in line.split(",")])
    col = {name: i for i, name in enumerate(header)}
    return {name: [r[col[name]] for r in rows] for name in ("x", "bedElevation", "waterDepth",
                                                             "waterSurface")}


def readInterFoam(case):
    """Locations (x) and {time: [hB per location]} of foamInterfaceHeight's height.dat."""
    path = os.path.join(case, "interFoam", "postProcessing", "foamInterfaceHeight", "0",
                        "height.dat")
    if not os.path.isfile(path):
        fail("%s not found (run interFoam/Allrun)" % path)
    xs, rows = [], {}
    with open(path) as f:
        for line in f:
            if line.startswith("# Location") and ":" in line:
                point = line.split(":", 1)[1].strip().strip("()").split()
                xs.append(float(point[0]))
            elif line.strip() and not line.startswith("#"):
                values = [float(v) for v in line.split()]
                rows[values[0]] = values[1::2]  # hB of each location (hB, hL pairs)
    return xs, rows


def readMultiphase(case):
    """(x, {time: bed}, {time: surface}) of the multiphaseInterFoam twin, or None if not run:
    bed = -BED + hB(alpha.sediment), surface = bed + hB(alpha.water) (integral definition)."""
    base = os.path.join(case, "multiphaseInterFoam", "postProcessing")
    files = [os.path.join(base, "foamInterfaceHeight" + n, "0", "height.dat")
             for n in ("Sediment", "Water")]
    if not all(os.path.isfile(f) for f in files):
        return None
    parsed = []
    for f in files:
        xs, rows = [], {}
        with open(f) as fh:
            for line in fh:
                if line.startswith("# Location") and ":" in line:
                    xs.append(float(line.split(":", 1)[1].strip().strip("()").split()[0]))
                elif line.strip() and not line.startswith("#"):
                    v = [float(w) for w in line.split()]
                    rows[v[0]] = v[1::2]
        parsed.append((xs, rows))
    xs = parsed[0][0]
    order = sorted(range(len(xs)), key=lambda k: xs[k])
    bed, surface = {}, {}
    for t, hs in parsed[0][1].items():
        hw = parsed[1][1].get(t)
        if hw is None:
            continue
        bed[t] = [-BED + hs[k] for k in order]
        surface[t] = [-BED + hs[k] + hw[k] for k in order]
    return [xs[k] for k in order], bed, surface


def atTime(rows, t):
    best = min(rows, key=lambda s: abs(s - t))
    if abs(best - t) > 1e-6:
        fail("interFoam has no write at t = %g (nearest %g)" % (t, best))
    return rows[best]


def ritter(x, t):
    """Water depth of Ritter's solution, dam at x = 0, reservoir depth H0 (the reflection
    from the upstream wall at x = -3 m reaches x = -1.1 m only at t = 1 s)."""
    c0 = math.sqrt(G * H0)
    if x <= -c0 * t:
        return H0
    if x >= 2 * c0 * t:
        return 0.0
    return (2 * c0 - x / t) ** 2 / (9 * G)


def interpolate(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - xs[lo]) / (xs[hi] - xs[lo])
    return ys[lo] * (1 - w) + ys[hi] * w


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def integral(xs, ys):
    return sum(0.5 * (ys[i] + ys[i + 1]) * (xs[i + 1] - xs[i]) for i in range(len(xs) - 1))


def sandVolume(s):
    return integral(s["x"], [b + BED for b in s["bedElevation"]])


def waterVolume(s):
    return integral(s["x"], s["waterDepth"])


def front(xs, depth):
    wet = [x for x, d in zip(xs, depth) if d > DRY]
    return max(wet) if wet else float("nan")


def readMeasured(path):
    if not os.path.isfile(path):
        fail("measured file %s not found" % path)
    data = {}
    with open(path) as f:
        lines = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    header = lines[0].split(",")
    col = {name: i for i, name in enumerate(header)}
    for name in ("t", "x", "waterSurface", "bed"):
        if name not in col:
            fail("%s: no column %s in the header %s" % (path, name, lines[0]))
    for line in lines[1:]:
        v = line.split(",")
        t = float(v[col["t"]])
        entry = data.setdefault(t, {"x": [], "waterSurface": [], "bed": []})
        for name in ("x", "waterSurface", "bed"):
            entry[name].append(float(v[col[name]]) if v[col[name]] else float("nan"))
    return data


def main(argv):
    case, measuredPath, plot, twin = ".", None, True, True
    i = 1
    while i < len(argv):
        if argv[i] == "-case" and i + 1 < len(argv):
            case = argv[i + 1]
            i += 1
        elif argv[i] == "-measured" and i + 1 < len(argv):
            measuredPath = argv[i + 1]
            i += 1
        elif argv[i] == "-noPlot":
            plot = False
        elif argv[i] == "-noInterFoam":
            twin = False
        else:
            fail("unknown argument %s (usage: validation.py [-case DIR] [-measured FILE] "
                 "[-noInterFoam] [-noPlot])" % argv[i])
        i += 1
    measured = readMeasured(measuredPath) if measuredPath else {}
    multiphase = readMultiphase(case)
    ifXs, ifRows = readInterFoam(case) if twin else ([], {})
    # The profile locations of foamInterfaceHeight are the ones after the 5 gauges: every 5 cm.
    order = sorted(range(len(ifXs)), key=lambda k: ifXs[k])
    c0 = math.sqrt(G * H0)

    initial = readSph(case, 0.0)
    results = []
    lines = ["# erodibleDamBreak2D: SPH (mobile bed) against interFoam (fixed bed) and Ritter "
             "(fixed frictionless bed); lengths in m, volumes in m^2 (per unit width)",
             "# t  rmsUp_SPH_interFoam  rmsUp_SPH_Ritter  rmsUp_interFoam_Ritter  "
             "rmsWet_SPH_interFoam  front_SPH  front_interFoam  front_Ritter  bedAtGate_SPH  "
             "bedMin_SPH  xBedMin_SPH  bedMax_SPH  xBedMax_SPH  sandVolume/t0  "
             "waterVolume/t0"]
    for t in TIMES:
        s = readSph(case, t)
        hB = atTime(ifRows, t) if twin else []
        fx = [ifXs[k] for k in order]
        fh = [hB[k] for k in order]
        # Water surfaces: SPH's above its moving bed, interFoam's above the fixed bed y = 0.
        upSphIf, upSphRitter, upIfRitter, wet = [], [], [], []
        for x, surf, depth in zip(s["x"], s["waterSurface"], s["waterDepth"]):
            hIf = interpolate(fx, fh, x) if twin else float("nan")
            if x < 0:
                upSphIf.append(surf - hIf)
                upSphRitter.append(surf - ritter(x, t))
            if twin and (depth > DRY or hIf > DRY):
                wet.append(surf - hIf)
        for x, h in zip(fx, fh):
            if x < 0:
                upIfRitter.append(h - ritter(x, t))
        bed = s["bedElevation"]
        iMin = min(range(len(bed)), key=lambda k: bed[k])
        iMax = max(range(len(bed)), key=lambda k: bed[k])
        r = {
            "t": t,
            "rmsUpSphIf": rms(upSphIf),
            "rmsUpSphRitter": rms(upSphRitter),
            "rmsUpIfRitter": rms(upIfRitter),
            "rmsWetSphIf": rms(wet),
            "frontSph": front(s["x"], s["waterDepth"]),
            "frontIf": front(fx, fh) if twin else float("nan"),
            "frontRitter": 2 * c0 * t,
            "bedAtGate": interpolate(s["x"], bed, 0.0),
            "bedMin": bed[iMin], "xBedMin": s["x"][iMin],
            "bedMax": bed[iMax], "xBedMax": s["x"][iMax],
            # Sand above the rigid bottom y = -BED and water between bed and surface, per unit
            # width, against the same integrals of the profiles at t = 0: the readout bias of
            # the sampled levels (a fraction of dp at a free surface) cancels.
            "sand": sandVolume(s) / sandVolume(initial),
            "water": waterVolume(s) / waterVolume(initial),
        }
        if multiphase:
            mx = multiphase[0]
            mBed, mSurf = atTime(multiphase[1], t), atTime(multiphase[2], t)
            r["mpBed"], r["mpSurf"] = mBed, mSurf
            # Over the reach where either bed has moved by more than DRY (the rest of the
            # flume is undisturbed in both).
            r["rmsBedMultiphase"] = rms([interpolate(mx, mBed, x) - b
                                         for x, b in zip(s["x"], bed)
                                         if max(abs(b), abs(interpolate(mx, mBed, x))) > DRY])
            r["rmsSurfMultiphase"] = rms([interpolate(mx, mSurf, x) - w
                                          for x, w, d in zip(s["x"], s["waterSurface"],
                                                             s["waterDepth"])
                                          if d > DRY or interpolate(mx, mSurf, x)
                                          - interpolate(mx, mBed, x) > DRY])
        if t in measured:
            m = measured[t]
            r["rmsSurfMeasured"] = rms([interpolate(s["x"], s["waterSurface"], x) - y
                                        for x, y in zip(m["x"], m["waterSurface"])
                                        if not math.isnan(y)])
            r["rmsBedMeasured"] = rms([interpolate(s["x"], bed, x) - y
                                       for x, y in zip(m["x"], m["bed"]) if not math.isnan(y)])
        results.append((r, s, fx, fh))
        lines.append("%g  %.4f  %.4f  %.4f  %.4f  %.3f  %.3f  %.3f  %.4f  %.4f  %.3f  %.4f  %.3f"
                     "  %.4f  %.4f" % (t, r["rmsUpSphIf"], r["rmsUpSphRitter"], r["rmsUpIfRitter"],
                                        r["rmsWetSphIf"], r["frontSph"], r["frontIf"],
                                        r["frontRitter"], r["bedAtGate"], r["bedMin"],
                                        r["xBedMin"], r["bedMax"], r["xBedMax"], r["sand"],
                                        r["water"]))
        if "rmsBedMultiphase" in r:
            lines.append("# t = %g: SPH against multiphaseInterFoam (viscoplastic sand): RMS bed "
                         "(where either has moved) %.4f m, water surface (wetted) %.4f m"
                         % (t, r["rmsBedMultiphase"], r["rmsSurfMultiphase"]))
        if "rmsSurfMeasured" in r:
            lines.append("# t = %g: RMS against the measurements: water surface %.4f m, bed %.4f m"
                         % (t, r["rmsSurfMeasured"], r["rmsBedMeasured"]))

    out = os.path.join(case, "postProcessing", "validation")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "numbers.dat"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("erodibleDamBreak2D: numbers in %s" % os.path.join(out, "numbers.dat"))

    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(len(TIMES), 1, figsize=(9, 2.3 * len(TIMES)), sharex=True)
        for ax, (r, s, fx, fh) in zip(axes, results):
            t = r["t"]
            xr = [-2 + 0.01 * k for k in range(451)]
            ax.axhline(0, color="0.75", lw=0.8, ls=":")
            ax.plot(xr, [ritter(x, t) for x in xr], color="0.5", lw=1, ls="--",
                    label="Ritter, fixed bed")
            if twin:
                ax.plot(fx, fh, color="tab:cyan", lw=1.2, ls="-.", label="interFoam, fixed bed")
            if multiphase:
                ax.plot(multiphase[0], r["mpSurf"], color="tab:purple", lw=1, ls=":",
                        label="multiphaseInterFoam water")
                ax.plot(multiphase[0], r["mpBed"], color="tab:red", lw=1, ls=":",
                        label="multiphaseInterFoam bed")
            ax.fill_between(s["x"], [-BED] * len(s["x"]), s["bedElevation"], color="#d8c08a",
                            lw=0)
            ax.plot(s["x"], s["bedElevation"], color="#8a5a00", lw=1.6, label="SPH bed")
            ax.plot(s["x"], s["waterSurface"], color="tab:blue", lw=1.6, label="SPH water")
            if t in measured:
                m = measured[t]
                ax.plot(m["x"], m["waterSurface"], "o", ms=3, mfc="none", color="tab:blue",
                        label="Spinewine & Zech, water")
                ax.plot(m["x"], m["bed"], "s", ms=3, mfc="none", color="#8a5a00",
                        label="Spinewine & Zech, bed")
            ax.set_xlim(-2, 2.5)
            ax.set_ylim(-BED - 0.02, 0.4)
            ax.set_ylabel("y [m]")
            ax.text(0.99, 0.06, "t = %g s" % t, transform=ax.transAxes, ha="right",
                    bbox=dict(facecolor="white", edgecolor="none", alpha=0.8))
        axes[0].legend(loc="upper right", fontsize=7, ncol=2)
        axes[-1].set_xlabel("x [m] (gate at x = 0)")
        fig.suptitle("Erodible dam break (Spinewine & Zech 2007 set-up): water and bed interfaces",
                     fontsize=10)
        fig.tight_layout()
        png = os.path.join(out, "interfaces.png")
        fig.savefig(png, dpi=120)
        print("erodibleDamBreak2D: plot %s" % os.path.abspath(png))


if __name__ == "__main__":
    main(sys.argv)
