scour_add_gtest(testFileContents LABELS unit SOURCES testFileContents.C LIBS caseIO)
