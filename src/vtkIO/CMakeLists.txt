# vtkIO: VTK XML PolyData (.vtp) of particle clouds (and of the SPH cloud of sphCase), written through VTK's vtkXMLPolyDataWriter
# (appended raw binary, zlib), and the .vtp.series JSON index ParaView opens as one time series.
file(GLOB vtkIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(vtkIO STATIC ${vtkIO_SOURCES})
target_include_directories(vtkIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtkIO PUBLIC caseIO sphCase)
# Without VTK (SCOUR_HAVE_VTK off, top CMakeLists.txt) the writer is compiled out: vtpWriterBuilt()
# is false and writeVtp a FatalError; the point cloud and the .series index need no VTK.
if(SCOUR_HAVE_VTK)
    target_link_libraries(vtkIO PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
    target_compile_definitions(vtkIO PRIVATE SCOUR_HAVE_VTK)
    vtk_module_autoinit(TARGETS vtkIO MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
endif()
scour_warnings(vtkIO)
