# Post-processing utilities (issue 6).
add_subdirectory(sphToFoam)     # SPH particles -> volume fields on a polyMesh
add_subdirectory(sphBedProfile) # bed elevation and water surface along sample lines
# Water levels, probes and comparisons (probes branch).
add_subdirectory(sphProbes)           # probes and water levels of the SPH particles
add_subdirectory(foamInterfaceHeight) # the interfaceHeight of an interFoam case
add_subdirectory(sphCompare)          # SPH vs Eulerian vs measured: differences and plots
