#!/usr/bin/env python3
"""poiseuille: the SPH velocity profiles against the start-up series solution of Morris et al.
(1997), tabulated in ../shared/data/validation/analytic_poiseuille_transient_morris1997.csv.

Profile: the mean x velocity of each row of fluid particles, taken at the table's heights by the
quadratic through the three nearest rows; the error at each table time over the interior points
0 < y < L (the wall values are boundary conditions):
    L2  = sqrt(sum (u - u_exact)^2 / sum u_exact^2),   max = max |u - u_exact| / max u_exact.
Also the centre-line velocity of the sphProbes function (postProcessing/centreLine/0/U) against
the series.  Writes validation/profileErrors.dat, validation/profiles.png and
validation/centreLine.png.  Run by Allrun; /usr/bin/python3 with numpy, matplotlib and vtk."""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the tutorials folder

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation as sv  # noqa: E402

L, nu, F = 1e-3, 1e-6, 2e-4  # Morris et al. (1997); system/sphDict bodyForce, sphProperties nu
table = sv.read_csv(sv.shared_data_file("analytic_poiseuille_transient_morris1997.csv"))
times = [0.0225, 0.045, 0.1125, 0.225]

series = sv.read_series()
dp = sv.lattice_spacing(sv.read_cloud(sv.at_time(series, 0.0)))
y = table["y_m"]
interior = (y > 0) & (y < L)
rows, profiles = [], []
print("poiseuille: %d particles across (dp = %g m)" % (round(L / dp), dp))
print("%10s %10s %10s" % ("t [s]", "L2 [%]", "max [%]"))
for t in times:
    cloud = sv.read_cloud(sv.at_time(series, t))
    z, u = sv.row_means(cloud, dp)
    exact = table["u_t%gs" % t]
    usph = np.array([sv.quadratic_at(z, u, yy) for yy in y[interior]])
    e = usph - exact[interior]
    l2 = float(np.sqrt(np.sum(e**2) / np.sum(exact[interior] ** 2)))
    emax = float(np.max(np.abs(e)) / np.max(exact))
    rows.append((t, l2, emax))
    profiles.append((t, z, u))
    print("%10g %10.3f %10.3f" % (t, 100 * l2, 100 * emax))
sv.write_table("validation/profileErrors.dat", ["t[s]", "L2_relative", "max_relative"], rows)

plt = sv.pyplot()
fig, ax = plt.subplots(figsize=(5, 4))
fine = np.linspace(0, L, 201)
for k, (t, z, u) in enumerate(profiles):
    c = "C%d" % k
    ax.plot(sv.poiseuille_startup(fine, t, L, nu, F) * 1e6, fine * 1e3, "-", color=c,
            label="series, t = %g s" % t)
    ax.plot(u * 1e6, z * 1e3, "o", color=c, ms=3, mfc="none")
ax.set_xlabel("u [um/s]")
ax.set_ylabel("y [mm]")
ax.set_title("Poiseuille start-up: SPH rows (o), %d across" % round(L / dp))
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig("validation/profiles.png", dpi=80)

probe = "postProcessing/centreLine/0/U"
if os.path.isfile(probe):
    tc, uc = [], []
    for line in open(probe):
        if line.startswith("#"):
            continue
        s = line.replace("(", " ").replace(")", " ").split()
        tc.append(float(s[0]))
        uc.append(float(s[1]))
    tc, uc = np.array(tc), np.array(uc)
    ex = np.array([sv.poiseuille_startup(np.array([L / 2]), t, L, nu, F)[0] for t in tc])
    print("centre line: max |u - u_exact| / u_max = %.3f %%" % (100 * np.max(np.abs(uc - ex)) /
                                                              (F * L**2 / (8 * nu))))
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(tc, ex * 1e6, "-k", label="series")
    ax.plot(tc[::4], uc[::4] * 1e6, "o", ms=3, mfc="none", label="SPH (sphProbes)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("u(L/2) [um/s]")
    ax.legend()
    fig.tight_layout()
    fig.savefig("validation/centreLine.png", dpi=80)
print("wrote validation/profileErrors.dat, validation/profiles.png, validation/centreLine.png")
