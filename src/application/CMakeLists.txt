# application: what every ScourSPH executable shares: OpenFOAM's command line (ArgList), the log
# banner, run clocks and memory, and the SIGINT/SIGTERM stop request.
file(GLOB application_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(application STATIC ${application_SOURCES})
target_include_directories(application PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(application PUBLIC caseIO)
scour_warnings(application)
