# tests/parallel: the MPI domain decomposition (issue 10).  testDecomposition (unit):
# decomposeParDict and the boxes; testParallelRun (label mpi): mpirun -np 2 and -np 3
# scourSphFoam -parallel against the serial run, and restarts across.  Only when MPI was found.
# testCountedReduction: Backend::reduceCounted (the ranks' owned-only time step maxima) on the
# CPU (unit) and, when CUDA is built, on the GPU (label cuda; needs no MPI).
scour_add_gtest(testCountedReduction LABELS unit SOURCES testCountedReduction.C LIBS sph)
if(TARGET sphCuda)
    scour_add_gtest(testCountedReductionCuda LABELS cuda SOURCES testCountedReduction.C LIBS sph)
    target_compile_definitions(testCountedReductionCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
endif()
if(NOT TARGET parallel)
    return()
endif()
scour_add_gtest(testDecomposition LABELS unit SOURCES testDecomposition.C LIBS parallel)

find_program(SCOUR_MPIRUN NAMES mpirun mpiexec)
if(NOT SCOUR_MPIRUN)
    message(STATUS "ScourSPH: mpirun not found: tests/parallel/testParallelRun not built")
    return()
endif()
scour_add_gtest(testParallelRun LABELS mpi SOURCES testParallelRun.C LIBS sphCase TIMEOUT 900)
target_compile_definitions(testParallelRun PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_MPIRUN="${SCOUR_MPIRUN}")
add_dependencies(testParallelRun scourSphFoam sphCreateParticles)
