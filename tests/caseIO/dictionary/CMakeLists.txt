scour_add_gtest(testDictionary LABELS unit SOURCES testDictionary.C LIBS caseIO)
