# The tutorials run end to end at a coarse resolution in a temporary copy (label physics).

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
