# vtkIO: VTK XML PolyData (.vtp) of particle clouds (and of the SPH cloud of sphCase), written through VTK's vtkXMLPolyDataWriter
# (appended raw binary, zlib), and the .vtp.series JSON index ParaView opens as one time series.
file(GLOB vtkIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(vtkIO STATIC ${vtkIO_SOURCES})
target_include_directories(vtkIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtkIO PUBLIC caseIO sphCase PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
vtk_module_autoinit(TARGETS vtkIO MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
scour_warnings(vtkIO)
