# sphToFoam: the SPH cloud mapped onto a polyMesh as volume fields.  Everything but main() is
# the library sphToFoamLib.
add_library(sphToFoamLib STATIC SphToFoam.C)
target_include_directories(sphToFoamLib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphToFoamLib PUBLIC sampling sphCase caseIO)
scour_warnings(sphToFoamLib)

add_executable(sphToFoam sphToFoam.C)
target_link_libraries(sphToFoam PRIVATE sphToFoamLib application OpenMP::OpenMP_CXX)
scour_warnings(sphToFoam)
scour_install_binary(sphToFoam)
