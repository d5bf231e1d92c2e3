# tests/utilities: the post-processing utilities (issue 6).
# --- sampling library, sphToFoam, sphBedProfile -------------------------------------------------
scour_add_gtest(testSampling LABELS unit SOURCES testSampling.C LIBS sampling)
# --- end of sampling library, sphToFoam, sphBedProfile ------------------------------------------
