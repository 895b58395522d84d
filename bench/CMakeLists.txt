# Benchmarks (not tests): bench/run_benchmarks.sh prints the figures of docs/performance.md.
add_executable(microimpact-bench bench_impact.cpp)
target_link_libraries(microimpact-bench PRIVATE microimpact_core benchmark::benchmark microimpact_numerics)
set_target_properties(microimpact-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
