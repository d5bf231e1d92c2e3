# tests/solver: the case library (unit) and scourSphFoam end to end with the real OpenFOAM tools
# and Debian's ParaView (label openfoam).
scour_add_gtest(testSphCase LABELS unit SOURCES testSphCase.C LIBS sphCase)

scour_add_gtest(testScourSphFoam LABELS openfoam SOURCES testScourSphFoam.C
    LIBS sphCase VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry)
target_compile_definitions(testScourSphFoam PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>"
    # Debian's python3-paraview, unpacked by Allwmake (it conflicts with libvtk9-dev's python3-vtk9)
    SCOUR_PARAVIEW_PYTHONPATH="${PROJECT_SOURCE_DIR}/platforms/paraview/usr/lib/python3/dist-packages")
add_dependencies(testScourSphFoam scourSphFoam sphCreateParticles)
vtk_module_autoinit(TARGETS testScourSphFoam MODULES VTK::CommonCore VTK::CommonDataModel
    VTK::IOXML VTK::IOGeometry)

scour_add_gtest(testFunctionObjects LABELS unit SOURCES testFunctionObjects.C LIBS functionObjects)
scour_add_gtest(testVtkIO LABELS unit SOURCES testVtkIO.C
    LIBS vtkIO VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(testVtkIO PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
vtk_module_autoinit(TARGETS testVtkIO MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
scour_add_gtest(testSphCloudFoamToVTK LABELS openfoam SOURCES testSphCloudFoamToVTK.C
    LIBS sphCase VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(testSphCloudFoamToVTK PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph
    ${PROJECT_SOURCE_DIR}/tests/caseIO/output)
vtk_module_autoinit(TARGETS testSphCloudFoamToVTK MODULES VTK::CommonCore VTK::CommonDataModel
    VTK::IOXML)

# Reliability (issue 9, docs/reliability.md): the checks (unit) and runs of scourSphFoam on a tiny
# tank under injected faults (SIGKILL mid-write, RLIMIT_FSIZE, blow-ups) and the soak run.
scour_add_gtest(testReliability LABELS unit SOURCES testReliability.C LIBS sphCase)
target_compile_definitions(testReliability PRIVATE SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>")
scour_add_gtest(testReliabilityRuns LABELS physics SOURCES testReliabilityRuns.C LIBS sphCase)
target_compile_definitions(testReliabilityRuns PRIVATE SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>")
add_dependencies(testReliabilityRuns scourSphFoam)
scour_add_gtest(testSoak LABELS physics SOURCES testSoak.C LIBS sphCase)
target_compile_definitions(testSoak PRIVATE SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>")
add_dependencies(testSoak scourSphFoam)

# Region downloads of the function objects (issue 8, docs/validation.md): sphProbes' files with
# only the cells around its probes fetched from the engine against those with every particle.
scour_add_gtest(testSphRunRegionDownloads LABELS physics SOURCES testSphRunRegionDownloads.C
    LIBS sphCase)
target_compile_definitions(testSphRunRegionDownloads PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>")
add_dependencies(testSphRunRegionDownloads scourSphFoam)
scour_add_gtest(testSampledRegions LABELS unit SOURCES testSampledRegions.C LIBS functionObjects)
