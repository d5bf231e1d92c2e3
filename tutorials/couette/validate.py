#!/usr/bin/env python3
"""couette: the SPH velocity profiles against the start-up series solution of Morris et al.
(1997), tabulated in ../shared/data/validation/analytic_couette_transient_morris1997.csv (the measures:
sphValidation.startup_channel_report).  Run by Allrun; /usr/bin/python3 with numpy, matplotlib
and vtk."""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the tutorials folder

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
import sphValidation as sv  # noqa: E402

L, nu, V0 = 1e-3, 1e-6, 2.5e-5  # Morris et al. (1997); system/sphDict motions, sphProperties nu
sv.startup_channel_report("couette", "Couette", "analytic_couette_transient_morris1997.csv",
                          lambda y, t: sv.couette_startup(y, t, L, nu, V0), L, V0, "V0")
