# geometry: what the pre-processor fills with particles.  A regular lattice at spacing dp, shapes
# with an inside test and a distance to their surface (box, cylinder, sphere, half-space,
# extruded polygon, closed triangulated surfaces read with VTK from STL/OBJ, the wall patches of a
# polyMesh), and the watertightness / orientation checks of surfaces.
# Sources are gathered from the sub-folders; include paths are relative to src/geometry.
# Without VTK (SCOUR_HAVE_VTK off, top CMakeLists.txt) the three VTK steps, reading STL/OBJ,
# the edge checks of a surface and the nearest-point locator, are compiled out and raise a
# FatalError saying that this build has no VTK; everything else is the same.
file(GLOB_RECURSE geometry_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(geometry STATIC ${geometry_SOURCES})
target_include_directories(geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geometry PUBLIC caseIO Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
if(SCOUR_HAVE_VTK)
    target_link_libraries(geometry
        PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::FiltersCore)
    target_compile_definitions(geometry PRIVATE SCOUR_HAVE_VTK)
endif()
scour_warnings(geometry)
