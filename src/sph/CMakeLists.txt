# sph: the SPH engine (issue 3).
