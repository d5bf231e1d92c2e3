# tests/tutorials: the validation tutorials of tutorials/ (issue 8) run as a user runs them
# (Allrun in a copy of the case folder, at its coarse resolution, with this build's applications
# on PATH), their results against the analytical solutions and the data (label physics).
# One block per helper; each test file is named after its tutorial.

# --- damBreakMartinMoyce, poiseuille, couette, binghamPoiseuille -------------------------------
foreach(tutorial DamBreakMartinMoyce Poiseuille Couette BinghamPoiseuille)
    scour_add_gtest(test${tutorial} LABELS physics SOURCES test${tutorial}.C LIBS sphCase
        TIMEOUT 300)
    target_include_directories(test${tutorial} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
    target_compile_definitions(test${tutorial} PRIVATE
        SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
        SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>"
        SCOUR_SPHPROBES="$<TARGET_FILE:sphProbes>")
    add_dependencies(test${tutorial} scourSphFoam sphCreateParticles sphProbes)
endforeach()
# --- end of damBreakMartinMoyce, poiseuille, couette, binghamPoiseuille ------------------------

# --- erodibleDamBreak3D -------------------------------------------------------------------------
scour_add_gtest(testErodibleDamBreak3D LABELS physics SOURCES testErodibleDamBreak3D.C LIBS sphCase
    TIMEOUT 400)
target_include_directories(testErodibleDamBreak3D PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
target_compile_definitions(testErodibleDamBreak3D PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SPHPROBES="$<TARGET_FILE:sphProbes>"
    SCOUR_BEDPROFILE="$<TARGET_FILE:sphBedProfile>"
    SCOUR_SPHCOMPARE="$<TARGET_FILE:sphCompare>")
add_dependencies(testErodibleDamBreak3D scourSphFoam sphCreateParticles sphProbes sphBedProfile
    sphCompare)
# --- end of erodibleDamBreak3D ------------------------------------------------------------------

# erodibleDamBreak2D (tutB): its Allrun with the build's binaries, interFoam twin included.
scour_add_gtest(testErodibleDamBreak2D LABELS physics SOURCES testErodibleDamBreak2D.C TIMEOUT 600)
target_compile_definitions(testErodibleDamBreak2D PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_SPHCREATEPARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SPHBEDPROFILE="$<TARGET_FILE:sphBedProfile>"
    SCOUR_SPHTOFOAM="$<TARGET_FILE:sphToFoam>"
    SCOUR_FOAMINTERFACEHEIGHT="$<TARGET_FILE:foamInterfaceHeight>"
    SCOUR_SPHCOMPARE="$<TARGET_FILE:sphCompare>")
add_dependencies(testErodibleDamBreak2D scourSphFoam sphCreateParticles sphBedProfile sphToFoam
    foamInterfaceHeight sphCompare)

# soilCollapse (tutB): its Allrun at dp = 1 cm.
scour_add_gtest(testSoilCollapse LABELS physics SOURCES testSoilCollapse.C TIMEOUT 300)
target_compile_definitions(testSoilCollapse PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_SPHCREATEPARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SPHBEDPROFILE="$<TARGET_FILE:sphBedProfile>")
add_dependencies(testSoilCollapse scourSphFoam sphCreateParticles sphBedProfile)

# --- granularCollapse3D (novtk): Allrun -coarse, a = 0.5 at 8 particles across R0 ---------------
scour_add_gtest(testGranularCollapse3D LABELS physics SOURCES testGranularCollapse3D.C LIBS sphCase
    TIMEOUT 300)
target_include_directories(testGranularCollapse3D PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
target_compile_definitions(testGranularCollapse3D PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SPHPROBES="$<TARGET_FILE:sphProbes>")
add_dependencies(testGranularCollapse3D scourSphFoam sphCreateParticles sphProbes)
# --- end of granularCollapse3D ------------------------------------------------------------------

# --- granularCollapse2D: Allrun -a 0.5 -noValidation, 20 particles across L0 -------------------
scour_add_gtest(testGranularCollapse2D LABELS physics SOURCES testGranularCollapse2D.C LIBS sphCase
    TIMEOUT 400)
target_include_directories(testGranularCollapse2D PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
target_compile_definitions(testGranularCollapse2D PRIVATE
    SCOUR_SOLVER="$<TARGET_FILE:scourSphFoam>"
    SCOUR_CREATE_PARTICLES="$<TARGET_FILE:sphCreateParticles>"
    SCOUR_SPHPROBES="$<TARGET_FILE:sphProbes>")
add_dependencies(testGranularCollapse2D scourSphFoam sphCreateParticles sphProbes)
# --- end of granularCollapse2D ------------------------------------------------------------------
