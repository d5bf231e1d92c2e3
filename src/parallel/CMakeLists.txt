# parallel: MPI domain decomposition of the SPH engine (issue 10): the decomposition of the cell
# grid into boxes (system/decomposeParDict), the communicator, the packing of particles into
# messages and the distributed engine (halo exchange, migration, global reductions, gather for
# output, dynamic load balancing).  Built only when CMake's FindMPI finds MPI (Debian:
# libopenmpi-dev); SCOUR_HAVE_MPI is then a public compile definition.
option(SCOUR_ENABLE_MPI "Build the MPI library src/parallel (scourSphFoam -parallel)" ON)
if(NOT SCOUR_ENABLE_MPI)
    message(STATUS "ScourSPH: MPI disabled (SCOUR_ENABLE_MPI=OFF): no -parallel")
    return()
endif()
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
    message(STATUS "ScourSPH: MPI not found: no -parallel (Debian: apt-get install libopenmpi-dev openmpi-bin)")
    return()
endif()
message(STATUS "ScourSPH: MPI ON (${MPI_CXX_LIBRARY_VERSION_STRING})")
file(GLOB parallel_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(parallel STATIC ${parallel_SOURCES})
target_include_directories(parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(parallel PUBLIC sphCase sph caseIO MPI::MPI_CXX)
target_compile_definitions(parallel PUBLIC SCOUR_HAVE_MPI)
scour_warnings(parallel)
