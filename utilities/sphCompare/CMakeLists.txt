# sphCompare: SPH against Eulerian results and measurements.  Everything but main() is the
# library seriesComparison, which the tests (tests/utilities) call directly.
add_library(seriesComparison STATIC SeriesComparison.C)
target_include_directories(seriesComparison PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seriesComparison PUBLIC functionObjects caseIO)
scour_warnings(seriesComparison)

add_executable(sphCompare sphCompare.C)
target_link_libraries(sphCompare PRIVATE seriesComparison application)
scour_warnings(sphCompare)
scour_install_binary(sphCompare)
