# sphProbes: the sphProbes function object (src/functionObjects/SphProbes) run on written times.
add_executable(sphProbes sphProbes.C)
target_link_libraries(sphProbes PRIVATE functionObjects sampling sphCase application caseIO)
scour_warnings(sphProbes)
scour_install_binary(sphProbes)
