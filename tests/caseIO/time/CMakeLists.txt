scour_add_gtest(testTimeControl LABELS unit SOURCES testTimeControl.C LIBS caseIO)
