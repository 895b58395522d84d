# The Python module (label python): pytest files, one CTest test each, against the command line
# of the same build. Reported as SKIP, never as PASS, when the module is not built or pytest or
# numpy is missing (run_pytest.py exits 77); scripts/install-deps.sh installs them all.
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
list(SORT python_tests)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${scratch})
foreach(test_file IN LISTS python_tests)
  get_filename_component(name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  if(NOT MICROIMPACT_WITH_PYTHON OR NOT Python3_Interpreter_FOUND)
    add_test(NAME python.${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIP: the Python module is not built (cmake/python.cmake)")
    set_tests_properties(python.${name} PROPERTIES LABELS "python" SKIP_REGULAR_EXPRESSION "SKIP")
    continue()
  endif()
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${test_file}
           WORKING_DIRECTORY ${scratch})
  set_tests_properties(python.${name} PROPERTIES
    LABELS "python" SKIP_RETURN_CODE 77 TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${MICROIMPACT_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1;MICROIMPACT=$<TARGET_FILE:microimpact>;MICROIMPACT_SOURCE_DIR=${PROJECT_SOURCE_DIR};MICROIMPACT_SCRATCH=${scratch}/${name}")
endforeach()
