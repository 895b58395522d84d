# Comparison of the Fortran and C++ output tables (docs/formats.md), see README.md.
# microimpact-compare is the tool; microimpact-perturb is the helper its tests use to make
# copies of a table with one cell moved by a chosen number of ULPs or replaced.
add_executable(microimpact-compare compare_outputs.cpp columns.cpp physical.cpp table.cpp)
add_executable(microimpact-perturb perturb.cpp table.cpp)
# Safe flags whatever the user passes: the comparison relies on NaN and infinity tests.
foreach(_target IN ITEMS microimpact-compare microimpact-perturb)
  target_compile_features(${_target} PRIVATE cxx_std_20)
  target_link_libraries(${_target} PRIVATE microimpact_safe)
endforeach()
set_target_properties(microimpact-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
