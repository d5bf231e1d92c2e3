# bench/: benchmarks that print figures (not tests), run on a GPU machine by bench/deviceCheck.
# Each prints one line starting with BENCH per measurement; deviceCheck collects them.
if(SCOUR_HAVE_CUDA AND TARGET sph)
    add_executable(benchCellSort benchCellSort.cu)
    target_link_libraries(benchCellSort PRIVATE sph)
    scour_warnings(benchCellSort)
endif()
