# One library per concern.
add_subdirectory(caseIO)      # OpenFOAM dictionaries, meshes, clouds, fields, time control
add_subdirectory(sph)         # the SPH engine: evaluators, neighbour search, integrators, CPU and CUDA backends
add_subdirectory(application) # what every executable shares: command line, banner, clocks, stop signals
add_subdirectory(sphCase)     # case dictionaries -> engine parameters, the SPH cloud format
add_subdirectory(geometry)    # shapes, closed surfaces (STL/OBJ via VTK), polyMesh wall surfaces, the particle lattice
add_subdirectory(vtkIO)       # VTK XML PolyData of the particles (.vtp + .vtp.series)
add_subdirectory(functionObjects) # controlDict functions run during a run
add_subdirectory(sampling)    # particle data at points: Shepard interpolation, phase fractions, interface heights
add_subdirectory(parallel)    # MPI domain decomposition of the engine (scourSphFoam -parallel); only when MPI is found
