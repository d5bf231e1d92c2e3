# Post-processing utilities (issue 6).
add_subdirectory(sphToFoam)     # SPH particles -> volume fields on a polyMesh
add_subdirectory(sphBedProfile) # bed elevation and water surface along sample lines
