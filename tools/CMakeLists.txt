# Small programs around the fit (docs/model.md section 11): synthetic COR data from known
# parameters plus seeded noise (the README's example, the tests' data), the coverage study of
# the fit's 95 % intervals, and the timing of a 3-parameter fit (docs/performance.md).
foreach(tool synthetic_cor_data fit_coverage fit_timing)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE microimpact_io CLI11::CLI11 fmt::fmt microimpact_numerics microimpact_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
