# Fuzzing of the case-file reader (libFuzzer, clang only). Configured by fuzz/run_fuzz.sh in
# a build of its own with -DMICROIMPACT_FUZZ=ON and clang++.
add_executable(fuzz_case_reader fuzz_case_reader.cpp)
target_link_libraries(fuzz_case_reader PRIVATE microimpact_io)
target_compile_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer)
