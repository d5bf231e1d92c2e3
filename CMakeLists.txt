# ScourSPH: top-level build. Driven by ./Allwmake; see README.md.
cmake_minimum_required(VERSION 3.25)
project(ScourSPH VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCOUR_ENABLE_CUDA "Build the CUDA backend when nvcc is found" ON)
option(SCOUR_SANITIZE "Build with AddressSanitizer and UBSan (CPU backend only)" OFF)
option(SCOUR_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SCOUR_BUILD_TESTS "Build the GoogleTest suite" ON)
# For bare GPU machines (bench/deviceCheck): only the engine (src/sph), its tests and the
# benchmarks, which need no VTK, Eigen or zlib; caseIO is added when Eigen and zlib are found.
option(SCOUR_ENGINE_ONLY "Build only the SPH engine, its tests and bench/" OFF)
# VTK is optional for the applications: without it (a bare GPU machine, bench/deviceTutorial)
# scourSphFoam writes no VTK/*.vtp (it says so in its log; the OpenFOAM time directories with
# the lagrangian cloud are written as always) and sphCreateParticles reads no STL/OBJ surface and
# fills no polyMeshPatches wall (a FatalError says that VTK is needed); the tests that read VTK
# files back are left out.  ON: use VTK when find_package finds it; OFF: never.
option(SCOUR_ENABLE_VTK "Use VTK (.vtp output, STL/OBJ surfaces) when it is found" ON)
set(SCOUR_CUDA_ARCHITECTURES "90" CACHE STRING "CUDA architectures to build for (semicolon list)")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ScourWarnings)

# --- CUDA: optional, found at configure time ------------------------------------------------------
set(SCOUR_HAVE_CUDA OFF)
if(SCOUR_ENABLE_CUDA AND NOT SCOUR_SANITIZE)
    include(CheckLanguage)
    check_language(CUDA)
    if(CMAKE_CUDA_COMPILER)
        set(CMAKE_CUDA_ARCHITECTURES ${SCOUR_CUDA_ARCHITECTURES})
        enable_language(CUDA)
        set(CMAKE_CUDA_STANDARD 17)
        set(CMAKE_CUDA_STANDARD_REQUIRED ON)
        find_package(CUDAToolkit REQUIRED)
        set(SCOUR_HAVE_CUDA ON)
        message(STATUS "ScourSPH: CUDA backend ON (nvcc ${CMAKE_CUDA_COMPILER_VERSION}, sm ${CMAKE_CUDA_ARCHITECTURES})")
    endif()
endif()
if(NOT SCOUR_HAVE_CUDA)
    message(STATUS "ScourSPH: nvcc not found or CUDA disabled: building the CPU backend only")
endif()

if(SCOUR_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian packages (Allwmake installs them) ---------------------------------------
if(SCOUR_ENGINE_ONLY)
    find_package(ZLIB)
    find_package(Eigen3 3.3 NO_MODULE)
else()
    find_package(ZLIB REQUIRED)
    find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
find_package(OpenMP REQUIRED COMPONENTS CXX)
set(SCOUR_HAVE_VTK OFF)
if(NOT SCOUR_ENGINE_ONLY AND SCOUR_ENABLE_VTK)
    find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML IOGeometry FiltersCore)
    if(VTK_FOUND)
        set(SCOUR_HAVE_VTK ON)
        message(STATUS "ScourSPH: VTK ON (${VTK_VERSION}): .vtp output, STL/OBJ surfaces")
    endif()
endif()
if(NOT SCOUR_ENGINE_ONLY AND NOT SCOUR_HAVE_VTK)
    message(STATUS "ScourSPH: VTK not found or disabled (SCOUR_ENABLE_VTK=${SCOUR_ENABLE_VTK}): "
        "no VTK/*.vtp output, no STL/OBJ surfaces or polyMeshPatches walls, no tests that read "
        "VTK files (Debian: apt-get install libvtk9-dev)")
endif()
find_package(Threads REQUIRED)

set(SCOUR_INSTALL_BIN ${PROJECT_SOURCE_DIR}/platforms/bin)

if(SCOUR_ENGINE_ONLY)
    if(ZLIB_FOUND AND Eigen3_FOUND)
        add_subdirectory(src/caseIO)
    endif()
    add_subdirectory(src/sph)
else()
    add_subdirectory(src)
    add_subdirectory(applications)
    add_subdirectory(utilities)
endif()
add_subdirectory(bench)

if(SCOUR_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()
