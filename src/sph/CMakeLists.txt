# sph: the SPH engine (issue 3).  One static library `sph` with the physics (header-only SPH_HD
# functions), the CPU backend, the factory and the time loop; sources globbed from the
# sub-folders except backends/cuda.  When SCOUR_HAVE_CUDA, the CUDA backend's sources
# backends/cuda/*.cu form the library `sphCuda`, linked into `sph`, and SCOUR_HAVE_CUDA is a
# compile definition of both (the factory then offers "cuda").
file(GLOB_RECURSE sph_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
list(FILTER sph_SOURCES EXCLUDE REGEX "/backends/cuda/")
add_library(sph STATIC ${sph_SOURCES})
target_include_directories(sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sph PUBLIC OpenMP::OpenMP_CXX)
scour_warnings(sph)
# The CPU force loop: sqrt without the errno branch and call (no result changes; about 5% of the
# interaction, bench/NOTES.md).
set_source_files_properties(backends/cpu/CpuBackend.C PROPERTIES COMPILE_OPTIONS -fno-math-errno)

if(SCOUR_HAVE_CUDA)
    file(GLOB sphCuda_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/backends/cuda/*.cu)
    if(sphCuda_SOURCES)
        add_library(sphCuda STATIC ${sphCuda_SOURCES})
        target_include_directories(sphCuda PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
        target_compile_definitions(sphCuda PUBLIC SCOUR_HAVE_CUDA)
        # The host loops of the upload (backends/PositionTransfer.H, uploadParticles) on the
        # OpenMP threads: hundreds of millions of particles on a large card.
        target_link_libraries(sphCuda PUBLIC CUDA::cudart OpenMP::OpenMP_CXX)
        target_compile_options(sphCuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-fopenmp>)
        set_target_properties(sphCuda PROPERTIES CUDA_ARCHITECTURES "${CMAKE_CUDA_ARCHITECTURES}"
            POSITION_INDEPENDENT_CODE ON)
        scour_warnings(sphCuda)
        # The fast-division experiment (backends/cuda/FastInteraction.H): this file only.
        set_source_files_properties(backends/cuda/InteractionFastFloat.cu PROPERTIES
            COMPILE_OPTIONS "-prec-div=false;-prec-sqrt=false")
        target_link_libraries(sph PUBLIC sphCuda)
        target_compile_definitions(sph PUBLIC SCOUR_HAVE_CUDA)
    else()
        message(STATUS "ScourSPH: no CUDA backend sources in src/sph/backends/cuda: sph is CPU only")
    endif()
endif()
