# foamInterfaceHeight: the water level of an interFoam case (OpenFOAM's interfaceHeight
# definition and layout).  Everything but main() is the library eulerianInterfaceHeight, which
# the tests (tests/utilities) call directly.
add_library(eulerianInterfaceHeight STATIC FoamInterfaceHeight.C)
target_include_directories(eulerianInterfaceHeight PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eulerianInterfaceHeight PUBLIC functionObjects caseIO)
scour_warnings(eulerianInterfaceHeight)

add_executable(foamInterfaceHeight foamInterfaceHeight.C)
target_link_libraries(foamInterfaceHeight PRIVATE eulerianInterfaceHeight sampling application)
scour_warnings(foamInterfaceHeight)
scour_install_binary(foamInterfaceHeight)
