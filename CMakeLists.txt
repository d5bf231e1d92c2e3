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
# For bare GPU machines (bench/deviceCheck): only the libraries caseIO and sph, the engine's tests
# and the benchmarks; no VTK, no applications or utilities.
option(SCOUR_ENGINE_ONLY "Build only the SPH engine, its tests and bench/" OFF)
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
find_package(ZLIB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(NOT SCOUR_ENGINE_ONLY)
    find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOGeometry FiltersCore)
endif()
find_package(Threads REQUIRED)

set(SCOUR_INSTALL_BIN ${PROJECT_SOURCE_DIR}/platforms/bin)

if(SCOUR_ENGINE_ONLY)
    add_subdirectory(src/caseIO)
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
