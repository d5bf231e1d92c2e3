#!/usr/bin/env python3
"""damBreakMartinMoyce: the surge front and the residual column height against the measurements
of Martin & Moyce (1952), n^2 = 2, a = 2.25 in (../shared/data/validation/
martin_moyce_1952_surge_front_n2_a2.25in.csv and ..._residual_height_n2_a2.25in.csv).

From the particles of every written time (VTK/sph_<index>.vtp):
  front     z = the foremost fluid particle centre + dp/2 (so Z(0) = 1), Z = z / a,
            against T = t sqrt(2 g / a) (= n t sqrt(g / a));
  residual  eta = the highest fluid particle centre within dp of the back wall + dp/2,
            H = eta / (n^2 a), against tau = t sqrt(g / a).
The measured time origin is uncertain (the gate took a finite time to clear the column): the
simulation is compared dT = 0.15 earlier than the measurement (T_sim = T_exp - 0.15, tau_sim =
tau_exp - 0.15 / n), the middle of the 0.1-0.2 the data file's note gives; not fitted here.  The
errors at the stations (front 1.2 <= Z <= 4.2, residual tau <= 1.7, the ranges
tests/tutorials asserts) are printed with and without the shift.
Writes validation/surgeFront.dat, validation/residualHeight.dat and validation/*.png."""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the tutorials folder

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation as sv  # noqa: E402

a, g, n2 = 0.05715, 9.81, 2.0
shiftT = 0.15
scaleT, scaleTau = np.sqrt(2 * g / a), np.sqrt(g / a)

series = sv.read_series()
dp = sv.lattice_spacing(sv.read_cloud(sv.at_time(series, 0.0)))
t, Z, H = [], [], []
for time, path in series:
    c = sv.read_cloud(path)
    x = c["x"][sv.fluid(c)]
    t.append(time)
    Z.append((x[:, 0].max() + 0.5 * dp) / a)
    back = x[x[:, 0] < dp]
    H.append((back[:, 1].max() + 0.5 * dp) / (n2 * a) if len(back) else 0.0)
t, Z, H = np.array(t), np.array(Z), np.array(H)
T, tau = t * scaleT, t * scaleTau
sv.write_table("validation/history.dat", ["t[s]", "T", "Z", "tau", "H"],
               list(zip(t, T, Z, tau, H)))

front = sv.read_csv(sv.shared_data_file("martin_moyce_1952_surge_front_n2_a2.25in.csv"))
height = sv.read_csv(sv.shared_data_file("martin_moyce_1952_residual_height_n2_a2.25in.csv"))
print("damBreakMartinMoyce: %d particles across a (dp = %g m), %d written times" %
      (round(a / dp), dp, len(t)))

rows = []
sel = (front["Z"] >= 1.2) & (front["Z"] <= 4.2)
eF = np.interp(front["T"][sel] - shiftT, T, Z) / front["Z"][sel] - 1
e0 = np.interp(front["T"][sel], T, Z) / front["Z"][sel] - 1
for Te, Ze, e, en in zip(front["T"][sel], front["Z"][sel], eF, e0):
    rows.append((Te, Ze, Ze * (1 + e), e, en))
sv.write_table("validation/surgeFront.dat",
               ["T_exp", "Z_exp", "Z_sph(T_exp-0.15)", "rel_error", "rel_error_unshifted"], rows)
print("surge front, %d stations 1.2 <= Z <= 4.2: max |error| %.2f %%, RMS %.2f %% "
      "(unshifted: max %.2f %%, RMS %.2f %%)" %
      (sel.sum(), 100 * np.max(np.abs(eF)), 100 * np.sqrt(np.mean(eF**2)),
       100 * np.max(np.abs(e0)), 100 * np.sqrt(np.mean(e0**2))))

rows = []
selH = (height["tau"] > 0) & (height["tau"] <= 1.7)
eH = np.interp(height["tau"][selH] - shiftT / np.sqrt(n2), tau, H) / height["H"][selH] - 1
eH0 = np.interp(height["tau"][selH], tau, H) / height["H"][selH] - 1
for te, He, e, en in zip(height["tau"][selH], height["H"][selH], eH, eH0):
    rows.append((te, He, He * (1 + e), e, en))
sv.write_table("validation/residualHeight.dat",
               ["tau_exp", "H_exp", "H_sph(tau_exp-0.15/n)", "rel_error", "rel_error_unshifted"],
               rows)
print("residual height, %d stations tau <= 1.7: max |error| %.2f %%, RMS %.2f %% "
      "(unshifted: max %.2f %%, RMS %.2f %%)" %
      (selH.sum(), 100 * np.max(np.abs(eH)), 100 * np.sqrt(np.mean(eH**2)),
       100 * np.max(np.abs(eH0)), 100 * np.sqrt(np.mean(eH0**2))))

# The water level of the sphProbes function at x = 5 mm (postProcessing/levels/0/height.dat,
# OpenFOAM's interfaceHeight layout: time, then hB hL per location): the depth of the water
# column by the kernel-interpolated phase fraction, an independent measure of the residual height.
levels = "postProcessing/levels/0/height.dat"
tauL = HL = None
if os.path.isfile(levels):
    d = np.loadtxt(levels, comments="#")
    tauL, HL = d[:, 0] * scaleTau, d[:, 1] / (n2 * a)
    eL = np.interp(height["tau"][selH] - shiftT / np.sqrt(n2), tauL, HL) / height["H"][selH] - 1
    print("residual height from the sphProbes level at x = 5 mm: max |error| %.2f %%, RMS %.2f %%"
          % (100 * np.max(np.abs(eL)), 100 * np.sqrt(np.mean(eL**2))))

plt = sv.pyplot()
fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(front["T"], front["Z"], "ks", ms=4, mfc="none", label="Martin & Moyce (1952)")
ax.plot(T + shiftT, Z, "-", label="SPH, shifted by dT = %g" % shiftT)
ax.plot(T, Z, ":", color="C0", label="SPH, unshifted")
ax.set_xlim(0, 3.6)
ax.set_ylim(1, 4.5)
ax.set_xlabel("T = t sqrt(2g/a)")
ax.set_ylabel("Z = z/a")
ax.set_title("Surge front, %d particles across a" % round(a / dp))
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("validation/surgeFront.png", dpi=80)

fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(height["tau"], height["H"], "ks", ms=4, mfc="none", label="Martin & Moyce (1952)")
ax.plot(tau + shiftT / np.sqrt(n2), H, "-", label="SPH, shifted")
ax.plot(tau, H, ":", color="C0", label="SPH, unshifted")
if tauL is not None:
    ax.plot(tauL + shiftT / np.sqrt(n2), HL, "--", color="C1", lw=1,
            label="SPH level (sphProbes, x = 5 mm), shifted")
ax.set_xlim(0, tau.max())
ax.set_ylim(0, 1.05)
ax.set_xlabel("tau = t sqrt(g/a)")
ax.set_ylabel("H = eta/(n^2 a)")
ax.set_title("Residual height at the back wall")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("validation/residualHeight.png", dpi=80)
print("wrote validation/history.dat, surgeFront.dat, residualHeight.dat, surgeFront.png, "
      "residualHeight.png")
