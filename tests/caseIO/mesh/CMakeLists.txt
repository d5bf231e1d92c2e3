# polyMesh reading, list files and point location.
scour_add_gtest(testFoamListReader LABELS unit SOURCES testFoamListReader.C LIBS caseIO)
scour_add_gtest(testPolyMesh LABELS unit SOURCES testPolyMesh.C LIBS caseIO)
scour_add_gtest(testCellLocator LABELS unit SOURCES testCellLocator.C LIBS caseIO)
# Round trips through blockMesh, checkMesh, foamFormatConvert and postProcess; the throughput
# checks are here too (not unit: the sanitizer build is too slow for them).
scour_add_gtest(testMeshOpenFOAM LABELS openfoam SOURCES testMeshOpenFOAM.C LIBS caseIO TIMEOUT 120)
