# sphCase: the case dictionaries of an SPH run (system/sphDict, constant/sphProperties,
# constant/g) mapped onto the engine's Parameters, the 2-D plane mapping between case and engine
# coordinates, the derived numbers of the run summary, and the SPH cloud format of the time
# directories (shared by scourSphFoam and sphCreateParticles).
file(GLOB sphCase_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphCase STATIC ${sphCase_SOURCES})
target_include_directories(sphCase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphCase PUBLIC caseIO sph Eigen3::Eigen)
scour_warnings(sphCase)
