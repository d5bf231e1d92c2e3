#!/usr/bin/env python3
"""poiseuille: the SPH velocity profiles against the start-up series solution of Morris et al.
(1997), tabulated in ../shared/data/validation/analytic_poiseuille_transient_morris1997.csv (the measures:
sphValidation.startup_channel_report).  Run by Allrun; /usr/bin/python3 with numpy, matplotlib
and vtk."""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the tutorials folder

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation as sv  # noqa: E402

L, nu, F = 1e-3, 1e-6, 2e-4  # Morris et al. (1997); system/sphDict bodyForce, sphProperties nu
sv.startup_channel_report("poiseuille", "Poiseuille", "analytic_poiseuille_transient_morris1997.csv",
                          lambda y, t: sv.poiseuille_startup(y, t, L, nu, F), L,
                          F * L**2 / (8 * nu), "u_max")
