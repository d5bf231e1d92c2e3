scour_add_gtest(testDictionary LABELS unit SOURCES testDictionary.C LIBS caseIO)
# Needs Debian's OpenFOAM (foamDictionary) and its tutorials (openfoam-examples).
scour_add_gtest(testDictionaryOpenFOAM LABELS openfoam SOURCES testDictionaryOpenFOAM.C LIBS caseIO
    TIMEOUT 300)
