# The install test (label install): install into a temporary prefix, build a consumer project
# against it (find_package and pkg-config) and compare its impact with `microimpact run`.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DCASE=${MICROIMPACT_CASES_DIR}/cor_pf500_d000.toml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS "install" TIMEOUT 600)
