# The shape of the code (label structure): the layers point down only, and functions fit on a
# screen (scripts/check-sizes.py: none over 60 lines, no file over 400, unless it says why).
add_test(NAME structure.layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME structure.sizes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-sizes.py
                                        ${PROJECT_SOURCE_DIR})
else()
  # Reported as skipped, never as passed, where no Python exists.
  add_test(NAME structure.sizes COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no python3")
  set_tests_properties(structure.sizes PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP")
endif()
set_tests_properties(structure.layers structure.sizes PROPERTIES LABELS "structure")
