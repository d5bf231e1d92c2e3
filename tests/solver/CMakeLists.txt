# tests/solver: the case library (unit) and scourSphFoam end to end with the real OpenFOAM tools
# (label openfoam; scour_add_gtest passes one label to gtest_discover_tests: a second one would
# be read as a property name).
scour_add_gtest(testSphCase LABELS unit SOURCES testSphCase.C LIBS sphCase)

scour_add_gtest(testScourSphFoam LABELS openfoam SOURCES testScourSphFoam.C
    LIBS sphCase VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry)
target_compile_definitions(testScourSphFoam PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>")
add_dependencies(testScourSphFoam scourSphFoam sphCreateParticles)
vtk_module_autoinit(TARGETS testScourSphFoam MODULES VTK::CommonCore VTK::CommonDataModel
    VTK::IOXML VTK::IOGeometry)

scour_add_gtest(testFunctionObjects LABELS unit SOURCES testFunctionObjects.C LIBS functionObjects)
scour_add_gtest(testVtkIO LABELS unit SOURCES testVtkIO.C
    LIBS vtkIO VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS testVtkIO MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
