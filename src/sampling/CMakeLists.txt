# sampling: SPH particle data sampled at arbitrary points (cell centres, probes, lines): the
# Shepard-normalised kernel interpolation over a uniform cell grid, the SPH phase fractions
# (alpha.water, alpha.sediment), interface heights along vertical lines, the case settings a
# post-processor needs and OpenFOAM's time selection (-time, -latestTime).  Shared by the
# utilities sphToFoam, sphBedProfile and sphProbes.
file(GLOB sampling_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sampling STATIC ${sampling_SOURCES})
target_include_directories(sampling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sampling PUBLIC sphCase application caseIO sph Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
scour_warnings(sampling)
