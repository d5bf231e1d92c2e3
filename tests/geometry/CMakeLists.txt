# geometry: lattice counts of the primitive shapes, closed surfaces written and read with VTK.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOGeometry FiltersCore FiltersSources)
scour_add_gtest(testPrimitiveShapes LABELS unit SOURCES testPrimitiveShapes.C LIBS geometry)
scour_add_gtest(testSurfaceShape LABELS unit SOURCES testSurfaceShape.C
    LIBS geometry VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::FiltersCore VTK::FiltersSources)
