# Solvers and pre-processors (issue 4).
add_subdirectory(preProcessing/sphCreateParticles) # sphCreateParticles
