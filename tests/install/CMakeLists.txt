# The install test (label install): install into a temporary prefix, build a consumer project
# against it (find_package and pkg-config) and compare its impact with `microimpact run`; with
# the Python module, import the installed package from the prefix and compare it too.
set(python_args "")
if(MICROIMPACT_WITH_PYTHON)
  set(python_args -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${MICROIMPACT_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DCASE=${MICROIMPACT_CASES_DIR}/cor_pf500_d000.toml
                 ${python_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS "install" TIMEOUT 600)
