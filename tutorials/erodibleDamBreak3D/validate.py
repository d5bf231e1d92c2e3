#!/usr/bin/env python3
"""erodibleDamBreak3D: the SPH run against its shallowWaterFoam twin, Stoker's dam-break solution
and what the data file of Soares-Frazao et al. (2012) holds (../shared/data/validation/
soares_frazao_2012_setup_gauges.csv: the set-up, the gauge positions and the sections; NOT the
measured water-level series nor the final bed profiles, which are not available as numbers).

  gauges    the water depth above the bed and the water level above the fixed bottom at the 8
            gauges of test 2 against time: SPH (sphProbes waterDepth + sandDepth, every chunk of a
            restarted run joined), shallowWaterFoam (probes h, hTotal) and Stoker's 1-D solution
            for the same reservoir and tailwater depths (valid near the gate axis until the
            lateral expansion from the block corners arrives); the front arrival time at each
            gauge (depth 2 cm above its initial value) and the RMS SPH - shallowWaterFoam difference;
  sections  the bed elevation along y = 0.2, 0.7, 1.45 m at the last time (sphBedProfile) against
            the initial bed (z = 0.085 m): the deepest scour and the highest deposit (from x = -0.75 m on);
  mass      the volume sum(m / rho) of each phase, first and last written time (weak
            compressibility: within 1 %), and the particles of each phase.
Writes validation/gauges.dat, validation/sections.dat, validation/gauges.png,
validation/sections.png."""
import glob
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the tutorials folder

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation as sv  # noqa: E402

g = 9.81
bed0 = 0.085  # initial bed (sand top and fixed bed) above the fixed bottom [m]
hu, hd = 0.51 - bed0, 0.15 - bed0  # test 2: reservoir and tailwater depths above the bed [m]
gauges = [(0.64, -0.5), (0.64, -0.165), (0.64, 0.165), (0.64, 0.5),
          (2.34, -0.99), (2.34, -0.33), (2.34, 0.33), (2.34, 0.99)]


def stoker(hu, hd):
    """Stoker's wet-bed dam break (analytic_formulas.md; Delestre et al. 2013, SWASHES): the
    celerity cm = sqrt(g h2) of the state behind the bore, root of
    -8 g hd cm^2 (cu - cm)^2 + (cm^2 - g hd)^2 (cm^2 + g hd) = 0, by bisection."""
    cu = math.sqrt(g * hu)

    def f(c):
        return -8 * g * hd * c * c * (cu - c) ** 2 + (c * c - g * hd) ** 2 * (c * c + g * hd)

    lo, hi = math.sqrt(g * hd) * (1 + 1e-9), cu
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    cm = 0.5 * (lo + hi)
    u2 = 2 * (cu - cm)
    shock = 2 * cm * cm * (cu - cm) / (cm * cm - g * hd)
    return cu, cm, u2, shock


def stoker_depth(x, t, hu, hd):
    cu, cm, u2, shock = stoker(hu, hd)
    if t <= 0:
        return hu if x < 0 else hd
    xi = x / t
    if xi <= -cu:
        return hu
    if xi <= u2 - cm:
        return (2 * cu - xi) ** 2 / (9 * g)
    if xi <= shock:
        return cm * cm / g
    return hd


def read_height(pattern):
    """The hB columns of sphProbes' height.dat, every start-time folder of a restarted run joined
    (a later folder replaces the times from its start on)."""
    t, h = np.zeros(0), np.zeros((0, len(gauges)))
    for d in sorted(glob.glob(pattern), key=lambda p: float(os.path.basename(p))):
        f = os.path.join(d, "height.dat")
        if not os.path.isfile(f):
            continue
        a = np.loadtxt(f, comments="#", ndmin=2)
        if len(a) == 0:
            continue
        keep = t < a[0, 0] - 1e-12
        t = np.concatenate([t[keep], a[:, 0]])
        h = np.concatenate([h[keep], a[:, 1::2][:, :len(gauges)]])
    return t, h


def read_probes(path):
    a = np.loadtxt(path, comments="#", ndmin=2)
    return a[:, 0], a[:, 1:]


def arrival(t, h, rise=0.02):
    """The first time the depth is 2 cm above its initial value (the SPH tailwater is not
    0.065 m at every resolution: one particle layer at dp = 83 mm)."""
    above = np.nonzero(h > h[0] + rise)[0]
    return t[above[0]] if len(above) else float("nan")


os.makedirs("validation", exist_ok=True)
tS, hS = read_height("postProcessing/waterDepth/*")
tB, hB = read_height("postProcessing/sandDepth/*")
if len(tS) == 0:
    sys.exit("validate.py: no sphProbes water depths (postProcessing/waterDepth/*/height.dat)")
sand = np.array([np.interp(tS, tB, hB[:, k]) for k in range(len(gauges))]).T
levelS = sand + hS  # the water level above the fixed bottom

swe = "shallowWaterFoam/postProcessing/gauges/0"
haveSwe = os.path.isfile(os.path.join(swe, "h"))
if haveSwe:
    tW, hW = read_probes(os.path.join(swe, "h"))
    _, levelW = read_probes(os.path.join(swe, "hTotal"))

cu, cm, u2, shock = stoker(hu, hd)
print("erodibleDamBreak3D: Soares-Frazao et al. (2012) test 2, SPH to t = %.3g s" % tS[-1])
print("Stoker (1-D, reservoir %.3f m, tailwater %.3f m above the bed): h2 = %.4f m, u2 = %.3f m/s,"
      " bore %.3f m/s" % (hu, hd, cm * cm / g, u2, shock))
print("gauge  x      y       arrival SPH  shallowWaterFoam  Stoker [s]   RMS SPH-SWE depth [m]")
rows = []
for k, (x, y) in enumerate(gauges):
    aS = arrival(tS, hS[:, k])
    aW = arrival(tW, hW[:, k]) if haveSwe else float("nan")
    aT = x / shock
    rms = float("nan")
    if haveSwe:
        sel = tW <= tS[-1]
        rms = float(np.sqrt(np.mean((np.interp(tW[sel], tS, hS[:, k]) - hW[sel, k]) ** 2)))
    rows.append((k + 1, x, y, aS, aW, aT, rms, float(hS[:, k].max()), float(levelS[-1, k])))
    print("%5d  %.2f  %6.3f   %8.3f   %8.3f          %6.3f        %.4f" %
          (k + 1, x, y, aS, aW, aT, rms))
sv.write_table("validation/gauges.dat",
               ["gauge", "x", "y", "arrival_sph", "arrival_swe", "arrival_stoker",
                "rms_depth_sph_swe", "max_depth_sph", "final_level_sph"], rows)

plt = sv.pyplot()
fig, axes = plt.subplots(2, 4, figsize=(16, 7), sharex=True, sharey=True)
ts = np.linspace(0, tS[-1], 400)
for k, ax in enumerate(axes.flat):
    x, y = gauges[k]
    ax.plot(tS, levelS[:, k], "b-", label="SPH (sand + water)")
    if haveSwe:
        ax.plot(tW, levelW[:, k], "g--", label="shallowWaterFoam, fixed bed")
    ax.plot(ts, [bed0 + stoker_depth(x, t, hu, hd) for t in ts], "k:", label="Stoker 1-D")
    ax.set_title("gauge %d (x = %.2f, y = %.3f m)" % (k + 1, x, y))
    ax.grid(True, alpha=0.3)
    if k >= 4:
        ax.set_xlabel("t [s]")
    if k % 4 == 0:
        ax.set_ylabel("water level above the fixed bottom [m]")
axes.flat[0].legend(fontsize=8)
fig.suptitle("Soares-Frazao et al. (2012) test 2: water levels (no measured series available)")
fig.tight_layout()
fig.savefig("validation/gauges.png", dpi=110)

# The bed sections at the last time of sphBedProfile.
times = sorted(glob.glob("postProcessing/sphBedProfile/*"), key=lambda p: float(os.path.basename(p)))
if times:
    last = times[-1]
    fig, ax = plt.subplots(figsize=(10, 4.5))
    srows = []
    for name, style in (("y0.2", "b-"), ("y0.7", "g-"), ("y1.45", "r-")):
        f = os.path.join(last, name + "_bedElevation_waterDepth_waterSurface.csv")
        if not os.path.isfile(f):
            continue
        a = np.genfromtxt(f, delimiter=",", names=True)
        x, zb = a["x"], a["bedElevation"]
        ax.plot(x, zb, style, label="SPH, section %s m" % name[1:])
        # The statistics from x = -0.75 m on: within a kernel support (0.25 m at dp = 83 mm) of
        # the fixed bed's edge at x = -1 m the profile sees its wall particles.
        x, zb = x[x >= -0.75], zb[x >= -0.75]
        i, j = int(np.argmin(zb)), int(np.argmax(zb))
        srows.append((name[1:], float(zb[i] - bed0), float(x[i]), float(zb[j] - bed0), float(x[j])))
        print("section y = %s m at t = %s s: deepest scour %.4f m at x = %.2f m, highest deposit "
              "%+.4f m at x = %.2f m" % (name[1:], os.path.basename(last), zb[i] - bed0, x[i],
                                        zb[j] - bed0, x[j]))
    ax.axhline(bed0, color="k", ls=":", label="initial bed")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("bed elevation above the fixed bottom [m]")
    ax.set_title("bed sections at t = %s s (measured final profiles: not available as numbers)"
                 % os.path.basename(last))
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig("validation/sections.png", dpi=110)
    sv.write_table("validation/sections.dat",
                   ["section_y", "scour_m", "x_scour", "deposit_m", "x_deposit"], srows)

# Volume of each phase, first and last written time.
if not os.path.isfile(os.path.join("VTK", "sph.vtp.series")):
    # A device run (applications built without VTK; Alldevice brings back no snapshot above
    # 12 MiB): the particle counts of every write, from the solver's logs, instead of volumes.
    import re
    counts = []
    for log in sorted(glob.glob("log.scourSphFoam*")):
        with open(log) as f:
            counts += re.findall(r"^Writing time (\S+): (\d+) particles \((\d+) fluid", f.read(), re.M)
    if counts:
        print("no VTK/sph.vtp.series (a run without VTK): particles at the writes of the logs,"
              " t = %s s: %s fluid, t = %s s: %s fluid" % (counts[0][0], counts[0][2],
                                                           counts[-1][0], counts[-1][2]))
    else:
        print("no VTK/sph.vtp.series and no writes in log.scourSphFoam*: volumes not checked")
    print("validation/gauges.png written" + (", validation/sections.png written" if times else ""))
    sys.exit(0)
series = sv.read_series()
c0, c1 = sv.read_cloud(series[0][1]), sv.read_cloud(series[-1][1])
for phase, name in ((0, "water"), (1, "sand")):
    v = []
    for c in (c0, c1):
        m = sv.fluid(c) & (c["phase"] == phase)
        v.append(float(np.sum(c["mass"][m] / c["rho"][m])))
    n0 = int(np.sum(sv.fluid(c0) & (c0["phase"] == phase)))
    n1 = int(np.sum(sv.fluid(c1) & (c1["phase"] == phase)))
    print("%s: volume %.5f -> %.5f m3 (%+.3f %%), particles %d -> %d" %
          (name, v[0], v[1], 100 * (v[1] / v[0] - 1), n0, n1))
print("validation/gauges.png, validation/sections.png written")
