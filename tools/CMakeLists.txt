# Small programs around the fit (docs/model.md section 11): synthetic COR data from known
# parameters plus seeded noise (the README's example, the tests' data), the coverage study of
# the fit's 95 % intervals, and the timing of a 3-parameter fit (docs/performance.md).
foreach(tool synthetic_cor_data fit_coverage fit_timing)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE microimpact_io CLI11::CLI11 fmt::fmt microimpact_numerics microimpact_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()

# The coverage study takes minutes (2 x 60 fits), so it is not part of the default run:
# configure with -DMICROIMPACT_COVERAGE_STUDY=ON and run `ctest -L coverage`.
option(MICROIMPACT_COVERAGE_STUDY "Register the coverage study of the fit's intervals (ctest -L coverage)" OFF)
if(MICROIMPACT_COVERAGE_STUDY)
  add_test(NAME coverage.fit_sigma COMMAND fit_coverage --replicas 60)
  add_test(NAME coverage.fit_no_sigma COMMAND fit_coverage --replicas 60 --no-sigma --seed0 2000)
  set_tests_properties(coverage.fit_sigma coverage.fit_no_sigma PROPERTIES LABELS coverage TIMEOUT 1800)
endif()
