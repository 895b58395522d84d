# Study programs (not tests): microimpact-convergence prints the convergence study of the
# reference scheme against the adaptive mode as Markdown tables; microimpact-scatter-agreement
# compares the scatter bands of the two integrators within their sampling error.
add_executable(microimpact-convergence convergence_study.cpp)
target_link_libraries(microimpact-convergence PRIVATE microimpact_io fmt::fmt microimpact_numerics microimpact_warnings)
target_compile_definitions(microimpact-convergence PRIVATE
  MICROIMPACT_DEFAULT_CASES_DIR="${MICROIMPACT_CASES_DIR}")
set_target_properties(microimpact-convergence PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_executable(microimpact-scatter-agreement scatter_agreement.cpp)
target_link_libraries(microimpact-scatter-agreement PRIVATE microimpact_io fmt::fmt microimpact_numerics
                                                            microimpact_warnings)
target_compile_definitions(microimpact-scatter-agreement PRIVATE
  MICROIMPACT_DEFAULT_CASES_DIR="${MICROIMPACT_CASES_DIR}")
set_target_properties(microimpact-scatter-agreement PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
