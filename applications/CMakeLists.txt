# Solvers and pre-processors (issue 4).
add_subdirectory(solvers/scourSphFoam) # the single-phase SPH solver
