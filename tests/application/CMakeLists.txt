scour_add_gtest(testArgList LABELS unit SOURCES testArgList.C LIBS application)
