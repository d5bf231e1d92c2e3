# CUDA-specific tests of the CUDA backend (label cuda: they need a GPU and run on the GPU machine
# through bench/deviceCheck, never in CI).  The engine's backend-generic tests are compiled for
# "cuda" in tests/sph.  Host-compiled sources: they call the backend through its host API.
scour_add_gtest(testCudaDeviceMemory LABELS cuda SOURCES testCudaDeviceMemory.C LIBS sph)
scour_add_gtest(testCudaCellSort LABELS cuda SOURCES testCudaCellSort.C LIBS sph)
scour_add_gtest(testCudaBackend LABELS cuda SOURCES testCudaBackend.C LIBS sph)
target_include_directories(testCudaBackend PRIVATE ${PROJECT_SOURCE_DIR}/bench)
