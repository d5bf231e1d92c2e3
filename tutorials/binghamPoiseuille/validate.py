#!/usr/bin/env python3
"""binghamPoiseuille: the steady SPH velocity profile of the Bingham channel against the closed
form of analytic_formulas.md section 4 (tabulated, scaled, in
../shared/data/validation/analytic_bingham_herschel_bulkley_channel.csv, column bingham_xi0.25):
    u = G/(2 mu_p) [(h^2 - y^2) - 2 y0 (h - |y|)] for |y| >= y0,  u_plug = G (h - y0)^2/(2 mu_p),
with y measured from the centre line, y0 = tau_y / G.

Numbers at the last written time (the particles' rows of the initial lattice, mean y and u):
  profile   max over the rows of |u - u_exact(y_row)| / u_plug, and the relative L2 error;
  drift     max over the rows of |u(t_last) - u(t_before)| / u_plug (the flow must be steady);
  y0        the plug half-width from the shear rate: in the sheared layers |du/dy| = (G/mu_p)
            (|y| - y0), so y0 is the zero of the straight line fitted to |du/dy| between
            neighbouring rows (those between 30% and 90% of the largest, away from the wall and
            the plug edge, where the kernel smooths the kink of the profile);
  q         the flow rate per unit width, 2h times the mean u of all particles, against
            Buckingham-Reiner q = (2 G h^3 / (3 mu_p)) (1 - 1.5 xi + 0.5 xi^3).
Writes validation/binghamErrors.dat, validation/profile.png, validation/centreLine.png."""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the tutorials folder

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation as sv  # noqa: E402

h, G, mu, tauY = 0.01, 200.0, 1.0, 0.5  # system/sphDict (bodyForce x rho), sphProperties
y0 = tauY / G
xi = y0 / h
uPlug = G * (h - y0) ** 2 / (2 * mu)


def exact(y):
    a = np.minimum(np.maximum(np.abs(y), y0), h)
    return G / (2 * mu) * ((h**2 - a**2) - 2 * y0 * (h - a))


# The table of the validation data, cross-checked against the closed form used here.
table = sv.read_csv(sv.shared_data_file("analytic_bingham_herschel_bulkley_channel.csv"))
tableError = np.max(np.abs(exact(table["eta"] * h) / (G * h * h / (2 * mu)) -
                           table["bingham_xi0.25"]))
assert tableError < 1e-6, "closed form and table differ by %g" % tableError

series = sv.read_series()
dp = sv.lattice_spacing(sv.read_cloud(sv.at_time(series, 0.0)))
last, before = series[-1], series[-2]
c1, c0 = sv.read_cloud(last[1]), sv.read_cloud(before[1])
y1, u1 = sv.row_means(c1, dp)
_, u0 = sv.row_means(c0, dp)
y = y1 - h
ue = exact(y)
profile = float(np.max(np.abs(u1 - ue)) / uPlug)
l2 = float(np.sqrt(np.sum((u1 - ue) ** 2) / np.sum(ue**2)))
drift = float(np.max(np.abs(u1 - u0)) / uPlug)
gm = np.abs(np.diff(u1) / np.diff(y))  # |du/dy| between neighbouring rows
ym = 0.5 * (y[1:] + y[:-1])
sel = (gm >= 0.3 * gm.max()) & (gm <= 0.9 * gm.max())
slope, intercept = np.polyfit(np.abs(ym[sel]), gm[sel], 1)
y0sph = -intercept / slope
m = sv.fluid(c1)
q = 2 * h * float(np.mean(c1["U"][m, 0]))
qExact = 2 * G * h**3 / (3 * mu) * (1 - 1.5 * xi + 0.5 * xi**3)

print("binghamPoiseuille: %d particles across (dp = %g m), t = %g s" % (round(2 * h / dp), dp,
                                                                         last[0]))
print("  profile: max |u - u_exact| / u_plug = %.3f %%, L2 = %.3f %%" % (100 * profile, 100 * l2))
print("  drift %g -> %g s: %.3f %% of u_plug" % (before[0], last[0], 100 * drift))
print("  plug half-width y0 = %.4g m (exact %.4g m, %+.2f %%)" % (y0sph, y0,
                                                                100 * (y0sph / y0 - 1)))
print("  flow rate q = %.5g m^2/s (Buckingham-Reiner %.5g, %+.2f %%)" % (q, qExact,
                                                                       100 * (q / qExact - 1)))
sv.write_table("validation/binghamErrors.dat",
               ["t[s]", "profile_max_over_uPlug", "profile_L2", "drift_over_uPlug", "y0[m]",
                "y0_exact[m]", "q[m2/s]", "q_exact[m2/s]"],
               [(last[0], profile, l2, drift, float(y0sph), y0, q, qExact)])

plt = sv.pyplot()
fig, ax = plt.subplots(figsize=(5, 4))
fine = np.linspace(-h, h, 401)
ax.plot(exact(fine) * 1e3, (fine + h) * 1e3, "-k", label="closed form (Bingham)")
ax.plot(u1 * 1e3, y1 * 1e3, "o", ms=3, mfc="none", label="SPH rows, t = %g s" % last[0])
for s in (-1, 1):
    ax.axhline((h + s * y0) * 1e3, color="0.6", lw=0.8, ls="--")
ax.set_xlabel("u [mm/s]")
ax.set_ylabel("y [mm]")
ax.set_title("Bingham channel, %d across (plug: dashed)" % round(2 * h / dp))
ax.legend(fontsize=8)
fig.tight_layout()
os.makedirs("validation", exist_ok=True)
fig.savefig("validation/profile.png", dpi=80)

probe = "postProcessing/centreLine/0/U"
if os.path.isfile(probe):
    tc, uc = [], []
    for line in open(probe):
        if not line.startswith("#"):
            s = line.replace("(", " ").replace(")", " ").split()
            tc.append(float(s[0]))
            uc.append(float(s[1]))
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(tc, np.array(uc) * 1e3, "-", label="SPH (sphProbes), centre line")
    ax.axhline(uPlug * 1e3, color="k", ls="--", label="steady u_plug")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("u [mm/s]")
    ax.legend()
    fig.tight_layout()
    fig.savefig("validation/centreLine.png", dpi=80)
print("wrote validation/binghamErrors.dat, validation/profile.png, validation/centreLine.png")
