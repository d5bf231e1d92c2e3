# tests/utilities: the post-processing utilities (issue 6).
# --- sampling library, sphToFoam, sphBedProfile -------------------------------------------------
scour_add_gtest(testSampling LABELS unit SOURCES testSampling.C LIBS sampling)
# --- end of sampling library, sphToFoam, sphBedProfile ------------------------------------------

# --- water levels, probes and comparisons (probes branch) ---------------------------------------
scour_add_gtest(testSphCompare LABELS unit SOURCES testSphCompare.C LIBS seriesComparison)
target_compile_definitions(testSphCompare PRIVATE SCOUR_SPHCOMPARE="$<TARGET_FILE:sphCompare>")
add_dependencies(testSphCompare sphCompare)
# --- end of water levels, probes and comparisons ------------------------------------------------
