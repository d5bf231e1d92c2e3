# tests/utilities: the post-processing utilities (issue 6).
# --- sampling library, sphToFoam, sphBedProfile -------------------------------------------------
scour_add_gtest(testSampling LABELS unit SOURCES testSampling.C LIBS sampling)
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
    SCOUR_SPHCOMPARE="$<TARGET_FILE:sphCompare>")
add_dependencies(testDamBreakWaterLevels scourSphFoam sphCreateParticles sphProbes
    foamInterfaceHeight sphCompare)
# --- end of water levels, probes and comparisons ------------------------------------------------
