# tests/utilities: the post-processing utilities (issue 6).
# --- sampling library, sphToFoam, sphBedProfile -------------------------------------------------
scour_add_gtest(testSampling LABELS unit SOURCES testSampling.C LIBS sampling)
scour_add_gtest(testSphToFoam LABELS openfoam SOURCES testSphToFoam.C TIMEOUT 120
    LIBS sampling sphCase caseIO VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry)
target_include_directories(testSphToFoam PRIVATE ${PROJECT_SOURCE_DIR}/tests/preProcessing)
target_compile_definitions(testSphToFoam PRIVATE
    SCOUR_SPHTOFOAM="$<TARGET_FILE:sphToFoam>"
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>")
add_dependencies(testSphToFoam sphToFoam scourSphFoam sphCreateParticles)
vtk_module_autoinit(TARGETS testSphToFoam MODULES VTK::CommonCore VTK::CommonDataModel
    VTK::IOGeometry)
scour_add_gtest(testSphBedProfile LABELS openfoam SOURCES testSphBedProfile.C TIMEOUT 120
    LIBS sphCase caseIO)
target_include_directories(testSphBedProfile PRIVATE ${PROJECT_SOURCE_DIR}/tests/preProcessing)
target_compile_definitions(testSphBedProfile PRIVATE
    SCOUR_SPHBEDPROFILE="$<TARGET_FILE:sphBedProfile>"
    SCOUR_SPHTOFOAM="$<TARGET_FILE:sphToFoam>")
add_dependencies(testSphBedProfile sphBedProfile sphToFoam)
# --- end of sampling library, sphToFoam, sphBedProfile ------------------------------------------
