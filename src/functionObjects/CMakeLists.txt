# functionObjects: controlDict's `functions` run during a run, selected by `type` from a small
# run-time table (FunctionObjectTable.C lists the built-in types).
file(GLOB functionObjects_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(functionObjects STATIC ${functionObjects_SOURCES})
target_include_directories(functionObjects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(functionObjects PUBLIC sampling caseIO sphCase)
scour_warnings(functionObjects)
