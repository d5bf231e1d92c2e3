# tests/utilities: the post-processing utilities (issue 6).
# --- sampling library, sphToFoam, sphBedProfile -------------------------------------------------
scour_add_gtest(testSampling LABELS unit SOURCES testSampling.C LIBS sampling)
scour_add_gtest(testSphToFoam LABELS openfoam SOURCES testSphToFoam.C TIMEOUT 120
    LIBS sampling sphCase caseIO VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry)
target_include_directories(testSphToFoam PRIVATE ${PROJECT_SOURCE_DIR}/tests/preProcessing)
target_compile_definitions(testSphToFoam PRIVATE
    SCOUR_SPHTOFOAM="$<TARGET_FILE:sphToFoam>"
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>")
add_dependencies(testSphToFoam sphToFoam scourSphFoam sphCreateParticles)
vtk_module_autoinit(TARGETS testSphToFoam MODULES VTK::CommonCore VTK::CommonDataModel
    VTK::IOGeometry)
scour_add_gtest(testSphBedProfile LABELS openfoam SOURCES testSphBedProfile.C TIMEOUT 120
    LIBS sphCase caseIO)
target_include_directories(testSphBedProfile PRIVATE ${PROJECT_SOURCE_DIR}/tests/preProcessing)
target_compile_definitions(testSphBedProfile PRIVATE
    SCOUR_SPHBEDPROFILE="$<TARGET_FILE:sphBedProfile>"
    SCOUR_SPHTOFOAM="$<TARGET_FILE:sphToFoam>")
add_dependencies(testSphBedProfile sphBedProfile sphToFoam)
# --- end of sampling library, sphToFoam, sphBedProfile ------------------------------------------

# --- water levels, probes and comparisons (probes branch) ---------------------------------------
scour_add_gtest(testSphCompare LABELS unit SOURCES testSphCompare.C LIBS seriesComparison)
target_compile_definitions(testSphCompare PRIVATE SCOUR_SPHCOMPARE="$<TARGET_FILE:sphCompare>")
add_dependencies(testSphCompare sphCompare)
scour_add_gtest(testSphProbes LABELS unit SOURCES testSphProbes.C LIBS functionObjects)
scour_add_gtest(testDamBreakWaterLevels LABELS openfoam SOURCES testDamBreakWaterLevels.C
    LIBS eulerianInterfaceHeight seriesComparison TIMEOUT 300)
target_compile_definitions(testDamBreakWaterLevels PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_SPHCREATEPARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SPHPROBES="$<TARGET_FILE:sphProbes>"
    SCOUR_FOAMINTERFACEHEIGHT="$<TARGET_FILE:foamInterfaceHeight>"
    SCOUR_SPHCOMPARE="$<TARGET_FILE:sphCompare>"
    SCOUR_SPHTOFOAM="$<TARGET_FILE:sphToFoam>")
add_dependencies(testDamBreakWaterLevels scourSphFoam sphCreateParticles sphProbes
    foamInterfaceHeight sphCompare sphToFoam)
# --- end of water levels, probes and comparisons ------------------------------------------------
