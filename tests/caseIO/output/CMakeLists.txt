scour_add_gtest(testCloudFoamToVTK LABELS openfoam SOURCES testCloudFoamToVTK.C
    LIBS caseIO VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS testCloudFoamToVTK MODULES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
scour_add_gtest(testOutputWriters LABELS unit SOURCES testOutputWriters.C LIBS caseIO)
scour_add_gtest(testVolFieldsOpenFOAM LABELS openfoam SOURCES testVolFieldsOpenFOAM.C
    LIBS caseIO VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS testVolFieldsOpenFOAM MODULES VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
