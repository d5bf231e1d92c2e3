# sphBedProfile: bed elevation and water surface along sample lines.  Everything but main() is
# the library bedProfile.
add_library(bedProfile STATIC BedProfile.C)
target_include_directories(bedProfile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bedProfile PUBLIC sampling sphCase caseIO)
scour_warnings(bedProfile)

add_executable(sphBedProfile sphBedProfile.C)
target_link_libraries(sphBedProfile PRIVATE bedProfile application OpenMP::OpenMP_CXX)
scour_warnings(sphBedProfile)
scour_install_binary(sphBedProfile)
