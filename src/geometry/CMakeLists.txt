# geometry: what the pre-processor fills with particles.  A regular lattice at spacing dp, shapes
# with an inside test and a distance to their surface (box, cylinder, sphere, half-space,
# extruded polygon, closed triangulated surfaces read with VTK from STL/OBJ, the wall patches of a
# polyMesh), and the watertightness / orientation checks of surfaces.
# Sources are gathered from the sub-folders; include paths are relative to src/geometry.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry FiltersCore)
file(GLOB_RECURSE geometry_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(geometry STATIC ${geometry_SOURCES})
target_include_directories(geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geometry PUBLIC caseIO Eigen3::Eigen
    PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::FiltersCore OpenMP::OpenMP_CXX)
scour_warnings(geometry)
