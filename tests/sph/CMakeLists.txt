# SPH engine tests (issue 3).  Each test source is written once; the backend it runs on is the
# compile definition SCOUR_TEST_BACKEND ("cpu" by default).  The CPU executables carry the labels
# unit and physics; when the CUDA backend is built (target sphCuda), the same sources are compiled
# again with SCOUR_TEST_BACKEND="cuda" into executables labelled cuda (run on a GPU machine).
scour_add_gtest(testSphKernels LABELS unit SOURCES testSphKernels.C LIBS sph)
scour_add_gtest(testNeighbourWalk LABELS unit SOURCES testNeighbourWalk.C LIBS sph)
scour_add_gtest(testCellPosition LABELS unit SOURCES testCellPosition.C LIBS sph)
target_include_directories(testCellPosition PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_include_directories(testNeighbourWalk PRIVATE ${PROJECT_SOURCE_DIR}/bench)
scour_add_gtest(testLeanInteraction LABELS unit SOURCES testLeanInteraction.C LIBS sph)
target_include_directories(testLeanInteraction PRIVATE ${PROJECT_SOURCE_DIR}/bench)
scour_add_gtest(testWallSplit LABELS unit SOURCES testWallSplit.C LIBS sph)
target_include_directories(testWallSplit PRIVATE ${PROJECT_SOURCE_DIR}/bench)
scour_add_gtest(testReciprocalPath LABELS unit SOURCES testReciprocalPath.C LIBS sph)
target_include_directories(testReciprocalPath PRIVATE ${PROJECT_SOURCE_DIR}/bench)
scour_add_gtest(testParticleEos LABELS unit SOURCES testParticleEos.C LIBS sph)
target_include_directories(testParticleEos PRIVATE ${PROJECT_SOURCE_DIR}/bench)
# The liquid split of the lean multiphase interaction (LiquidOnlySearch.H): flags, variant, backend.
scour_add_gtest(testLiquidOnlySearch LABELS unit SOURCES testLiquidOnlySearch.C LIBS sph)
target_include_directories(testLiquidOnlySearch PRIVATE ${PROJECT_SOURCE_DIR}/bench)
# The row walk by kind (forEachNeighbourByKindRows): the pairs, the interaction, the liquid split.
scour_add_gtest(testRowWalk LABELS unit SOURCES testRowWalk.C LIBS sph)
target_include_directories(testRowWalk PRIVATE ${PROJECT_SOURCE_DIR}/bench)
# The parallel lattice set-up against its one-thread loops, the counts of the largest case.
scour_add_gtest(testLatticeFill LABELS unit SOURCES testLatticeFill.C LIBS sph)
target_include_directories(testLatticeFill PRIVATE ${PROJECT_SOURCE_DIR}/bench)
scour_add_gtest(testSphEngine LABELS unit SOURCES testSphEngine.C LIBS sph)
scour_add_gtest(testSphPhysics LABELS physics SOURCES testSphPhysics.C LIBS sph)
scour_add_gtest(testSphRestart LABELS unit SOURCES testSphRestart.C LIBS sph)
# The sediment skeleton at rest and on slopes (issue 5).
scour_add_gtest(testSedimentBed LABELS physics SOURCES testSedimentBed.C LIBS sph)
scour_add_gtest(testSedimentRheology LABELS physics SOURCES testSedimentRheology.C LIBS sph)
scour_add_gtest(testSedimentSuspension LABELS unit SOURCES testSedimentSuspension.C LIBS sph)
scour_add_gtest(testPorePressureSweep LABELS unit SOURCES testPorePressureSweep.C LIBS sph)
scour_add_gtest(testGranularCollapse LABELS physics SOURCES testGranularCollapse.C LIBS sph)

if(TARGET sphCuda)
    scour_add_gtest(testSphEngineCuda LABELS cuda SOURCES testSphEngine.C LIBS sph)
    target_compile_definitions(testSphEngineCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
    scour_add_gtest(testSphPhysicsCuda LABELS cuda SOURCES testSphPhysics.C LIBS sph)
    target_compile_definitions(testSphPhysicsCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
    scour_add_gtest(testSedimentBedCuda LABELS cuda SOURCES testSedimentBed.C LIBS sph)
    target_compile_definitions(testSedimentBedCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
    scour_add_gtest(testSedimentRheologyCuda LABELS cuda SOURCES testSedimentRheology.C LIBS sph)
    target_compile_definitions(testSedimentRheologyCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
    scour_add_gtest(testSedimentSuspensionCuda LABELS cuda SOURCES testSedimentSuspension.C LIBS sph)
    target_compile_definitions(testSedimentSuspensionCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
    # The collapses on the GPU, with the resolution the CPU cannot afford in CI (the test
    # MuISandOnTheStaticCoulombBaseAspectRatio{0p5,2,6}At20Across..., the only tests of this
    # executable).
    scour_add_gtest(testGranularCollapseCuda LABELS cuda TIMEOUT 1200 SOURCES testGranularCollapse.C
                    LIBS sph)
    target_compile_definitions(testGranularCollapseCuda PRIVATE SCOUR_TEST_BACKEND="cuda"
                               SCOUR_GRANULAR_COLLAPSE_GPU_RESOLUTION=1)
    scour_add_gtest(testSphBackendAgreement LABELS cuda SOURCES testSphBackendAgreement.C LIBS sph)
    target_compile_definitions(testSphBackendAgreement PRIVATE SCOUR_TEST_BACKEND="cuda")
    scour_add_gtest(testSphRestartCuda LABELS cuda SOURCES testSphRestart.C LIBS sph)
    target_compile_definitions(testSphRestartCuda PRIVATE SCOUR_TEST_BACKEND="cuda")
endif()
