# sphCreateParticles: the SPH pre-processor.  Everything but main() is the library
# particleCreation, which the tests (tests/preProcessing) call directly.
file(GLOB particleCreation_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
list(REMOVE_ITEM particleCreation_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sphCreateParticles.C)
add_library(particleCreation STATIC ${particleCreation_SOURCES})
target_include_directories(particleCreation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(particleCreation PUBLIC geometry sphCase caseIO PRIVATE OpenMP::OpenMP_CXX)
scour_warnings(particleCreation)

add_executable(sphCreateParticles sphCreateParticles.C)
target_link_libraries(sphCreateParticles PRIVATE particleCreation application)
scour_warnings(sphCreateParticles)
scour_install_binary(sphCreateParticles)
