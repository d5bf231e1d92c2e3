# libFuzzer targets (only in the clang sanitizer build: ./Allwmake -sanitize sets SCOUR_FUZZ=ON,
# and the whole build already has ASan + UBSan).  tests/Alltest runs every fuzz_<name> for 60 s
# on a copy of corpus/<name>/.
add_executable(fuzz_dictionary fuzzDictionary.C)
target_compile_options(fuzz_dictionary PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_dictionary PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_dictionary PRIVATE caseIO)
scour_warnings(fuzz_dictionary)
# Coverage feedback from the code under test, not only from the target's own file.
target_compile_options(caseIO PRIVATE -fsanitize=fuzzer-no-link)

add_executable(fuzz_polyMesh fuzzPolyMesh.C)
target_compile_options(fuzz_polyMesh PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_polyMesh PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_polyMesh PRIVATE caseIO)
scour_warnings(fuzz_polyMesh)

add_executable(fuzz_cloud fuzzCloud.C)
target_compile_options(fuzz_cloud PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_cloud PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_cloud PRIVATE sphCase)
scour_warnings(fuzz_cloud)
target_compile_options(sphCase PRIVATE -fsanitize=fuzzer-no-link)
