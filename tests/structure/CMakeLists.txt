# The shape of the code (label structure): the layers point down only, and functions fit on a
# screen (scripts/check-sizes.py: none over 60 lines, no file over 400, unless it says why),
# every file a comment or a document cites exists (check_citations.py), and the README stays a
# front page of at most 10 kB whose links, and those of docs/*.md, resolve (check_readme.py);
# the helpers once written several times (shortest, got, json_string, finite, csv_real,
# json_bool) are defined once (check_helpers.py), and the kernels hold only the rules they throw, none of the core's
# (check_rules.py).
add_test(NAME structure.layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME structure.sizes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-sizes.py
                                        ${PROJECT_SOURCE_DIR})
  foreach(check citations readme helpers rules)
    add_test(NAME structure.${check} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.py
                                             ${PROJECT_SOURCE_DIR})
  endforeach()
else()
  # Reported as skipped, never as passed, where no Python exists.
  foreach(check sizes citations readme helpers rules)
    add_test(NAME structure.${check} COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no python3")
    set_tests_properties(structure.${check} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP")
  endforeach()
endif()
set_tests_properties(structure.layers structure.sizes structure.citations structure.readme
                     structure.helpers structure.rules PROPERTIES LABELS "structure")
