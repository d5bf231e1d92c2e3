# ScourSPH test suite (GoogleTest, run by ctest).  Labels:
#   unit      fast unit tests; also run under AddressSanitizer + UBSan by tests/Alltest
#   openfoam  round trips through Debian's OpenFOAM binaries (blockMesh, foamToVTK, postProcess, ...)
#   physics   coarse physics cases against analytical solutions and measurements
#   cuda      the CUDA backend; needs a GPU, run on the device by bench/deviceCheck
include(GoogleTest)

# scour_add_gtest(<name> LABELS <labels...> SOURCES <files...> LIBS <libs...>)
function(scour_add_gtest name)
    cmake_parse_arguments(T "" "TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        SCOUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SCOUR_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
    scour_warnings(${name})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 600)
    endif()
    # A label list must reach the test properties as one value: escape its semicolons.
    string(REPLACE ";" "\\;" labels "${T_LABELS}")
    # The CUDA executables are built from the same test sources as the CPU ones: prefix their test
    # names, or ctest would see two tests of one name and keep only the last.
    set(prefix "")
    if("cuda" IN_LIST T_LABELS)
        set(prefix "cuda.")
    endif()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${prefix}"
        PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT})
endfunction()

add_subdirectory(sph)
# CUDA-specific tests of the CUDA backend (label cuda), beside the engine's backend-generic tests.
if(TARGET sphCuda AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/cuda/CMakeLists.txt)
    add_subdirectory(sph/cuda)
endif()
if(SCOUR_ENGINE_ONLY)
    # tests/parallel's engine tests (testCountedReduction, and its CUDA twin): Backend phases of
    # the parallel runs that need no MPI (the rest needs the parallel library, not built here).
    add_subdirectory(parallel)
    return()
endif()
# Without VTK (SCOUR_HAVE_VTK off: top CMakeLists.txt) the tests that read VTK files back or make
# surfaces with VTK are left out; the application library's tests and the tutorials' (which run
# the applications and read their OpenFOAM output) still build (docs/validation.md, "Without VTK").
if(NOT SCOUR_HAVE_VTK)
    message(STATUS "ScourSPH: no VTK: only the tests of tests/sph, tests/application, "
        "tests/tutorials and tests/parallel are built")
    add_subdirectory(application)
    add_subdirectory(tutorials)
    # tests/parallel reads no VTK files: the GPU machine's MPI runs and testCountedReductionCuda.
    add_subdirectory(parallel)
    return()
endif()
add_subdirectory(caseIO)
add_subdirectory(application)
add_subdirectory(solver)
add_subdirectory(geometry)
add_subdirectory(preProcessing)
add_subdirectory(utilities)
add_subdirectory(tutorials)
add_subdirectory(parallel)
if(SCOUR_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
    add_subdirectory(fuzz)
endif()
