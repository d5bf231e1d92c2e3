# libFuzzer targets (only in the clang sanitizer build: ./Allwmake -sanitize sets SCOUR_FUZZ=ON,
# and the whole build already has ASan + UBSan).  tests/Alltest runs every fuzz_<name> for 60 s
# on a copy of corpus/<name>/.
add_executable(fuzz_dictionary fuzzDictionary.C)
target_compile_options(fuzz_dictionary PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_dictionary PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_dictionary PRIVATE caseIO)
scour_warnings(fuzz_dictionary)
