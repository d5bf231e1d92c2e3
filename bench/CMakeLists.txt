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
