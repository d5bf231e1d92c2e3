# sphCreateParticles: particlesDict errors and cases without a mesh (unit), the interFoam damBreak
# case folder through blockMesh and foamToVTK (openfoam).
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry FiltersCore FiltersSources)
scour_add_gtest(testCreateParticles LABELS unit SOURCES testCreateParticles.C
    LIBS particleCreation VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::FiltersCore
         VTK::FiltersSources)
target_compile_definitions(testCreateParticles PRIVATE
    SCOUR_SPHCREATEPARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>")
add_dependencies(testCreateParticles sphCreateParticles scourSphFoam)
scour_add_gtest(testDamBreakParticles LABELS openfoam SOURCES testDamBreakParticles.C
    LIBS particleCreation TIMEOUT 120)
scour_add_gtest(testSnappyHexMeshWalls LABELS openfoam SOURCES testSnappyHexMeshWalls.C
    LIBS particleCreation TIMEOUT 120)
