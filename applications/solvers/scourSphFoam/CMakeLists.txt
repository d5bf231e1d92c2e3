# scourSphFoam: the single-phase SPH solver on an OpenFOAM case folder.
file(GLOB scourSphFoam_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_executable(scourSphFoam ${scourSphFoam_SOURCES})
target_link_libraries(scourSphFoam PRIVATE application sphCase vtkIO functionObjects sph caseIO
    OpenMP::OpenMP_CXX)
# -parallel: the MPI library when it was built (src/parallel; SCOUR_HAVE_MPI comes with it).
if(TARGET parallel)
    target_link_libraries(scourSphFoam PRIVATE parallel)
endif()
scour_warnings(scourSphFoam)
install(TARGETS scourSphFoam RUNTIME DESTINATION ${SCOUR_INSTALL_BIN})
