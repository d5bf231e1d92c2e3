# tests/solver: the case library (unit) and scourSphFoam end to end with the real OpenFOAM tools.
scour_add_gtest(testSphCase LABELS unit SOURCES testSphCase.C LIBS sphCase)
