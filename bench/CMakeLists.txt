# bench/: benchmarks that print figures (not tests), run on a GPU machine by bench/deviceCheck.
# Each prints one line starting with BENCH per measurement; deviceCheck collects them.
add_executable(damBreakBench damBreakBench.C)
target_link_libraries(damBreakBench PRIVATE sph)
scour_warnings(damBreakBench)

if(TARGET sphCuda)
    add_executable(benchCellSort benchCellSort.cu)
    target_link_libraries(benchCellSort PRIVATE sph)
    scour_warnings(benchCellSort)
endif()

# Host-only counts of the wall/fluid split of the cell ranges (docs/performance.md, session 7).
add_executable(wallSplitCount wallSplitCount.C)
target_link_libraries(wallSplitCount PRIVATE sph)
scour_warnings(wallSplitCount)

# Host-only SIMT model of the interaction kernel's issued instructions (docs/performance.md,
# session 8).
add_executable(warpIssueModel warpIssueModel.C)
target_link_libraries(warpIssueModel PRIVATE sph)
scour_warnings(warpIssueModel)

# One planar granular collapse with the levers of the a = 6 run-out as options (the set-up of
# tests/sph/testGranularCollapse.C; docs/sedimentModel.md, "Granular collapse (session 8)"); on
# the GPU through bench/deviceCollapseSweep.
add_executable(granularCollapseSweep granularCollapseSweep.C)
target_include_directories(granularCollapseSweep PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
target_link_libraries(granularCollapseSweep PRIVATE sph)
scour_warnings(granularCollapseSweep)
