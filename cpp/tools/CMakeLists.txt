# Study programs (not tests): microimpact-convergence prints the convergence study of the
# reference scheme against the adaptive mode as Markdown tables.
add_executable(microimpact-convergence convergence_study.cpp)
target_link_libraries(microimpact-convergence PRIVATE microimpact_io fmt::fmt microimpact_numerics microimpact_warnings)
target_compile_definitions(microimpact-convergence PRIVATE
  MICROIMPACT_DEFAULT_CASES_DIR="${MICROIMPACT_CASES_DIR}")
set_target_properties(microimpact-convergence PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
