# caseIO: everything ScourSPH reads from and writes to an OpenFOAM case folder.
# Debian's OpenFOAM v1912 ships no headers, so the formats are implemented here
# (see ../shared/docs/openfoam-interop.md for what the real tools accept).
# Sources are gathered per concern from the sub-folders (errors, streams, dictionary, mesh, output, time).
file(GLOB_RECURSE caseIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(caseIO STATIC ${caseIO_SOURCES})
target_include_directories(caseIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(caseIO PUBLIC ZLIB::ZLIB Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
scour_warnings(caseIO)
