# Solvers and pre-processors (issue 4).
add_subdirectory(preProcessing/sphCreateParticles) # sphCreateParticles
add_subdirectory(solvers/scourSphFoam) # the single-phase SPH solver
