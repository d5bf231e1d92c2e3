scour_add_gtest(testTimeControl LABELS unit SOURCES testTimeControl.C LIBS caseIO)
scour_add_gtest(testTimeOpenFOAM LABELS openfoam SOURCES testTimeOpenFOAM.C LIBS caseIO)
scour_add_gtest(testRunTime LABELS unit SOURCES testRunTime.C LIBS caseIO)
