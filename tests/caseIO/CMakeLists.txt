# caseIO tests, one folder per concern.
foreach(concern streams dictionary mesh output time)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/CMakeLists.txt)
        add_subdirectory(${concern})
    endif()
endforeach()
