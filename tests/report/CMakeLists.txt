# The fidelity report of `microimpact reproduce --report` in a real browser (headless Chromium;
# check_report.py): images load, the console is silent, the screenshot is not blank, every case
# agrees; one Fortran output with one cell moved by 1 ULP turns that curve red at that cell; a
# missing or failing Fortran program turns every case red. SKIP (exit 77) without chromium, which
# scripts/install-deps.sh installs.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py)
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(cases ${MICROIMPACT_CASES_DIR})
if(NOT Python3_Interpreter_FOUND)
  add_test(NAME report.browser COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no Python 3 interpreter for check_report.py")
  set_tests_properties(report.browser PROPERTIES LABELS "report" SKIP_REGULAR_EXPRESSION "SKIP")
  return()
endif()
if(NOT MICROIMPACT_WITH_FORTRAN)
  add_test(NAME report.browser COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no Fortran reference built, the page can only say so")
  set_tests_properties(report.browser PROPERTIES LABELS "report" SKIP_REGULAR_EXPRESSION "SKIP")
else()
  add_test(NAME report.browser COMMAND ${Python3_EXECUTABLE} ${check} $<TARGET_FILE:microimpact> ${cases} ${work}/browser)
  add_test(NAME report.corrupted_fortran
           COMMAND ${Python3_EXECUTABLE} ${check} $<TARGET_FILE:microimpact> ${cases} ${work}/corrupted
                   --corrupt cor_pf500_d035 60 "cor[-]" $<TARGET_FILE:microimpact-perturb>)
  set_tests_properties(report.browser report.corrupted_fortran PROPERTIES LABELS "report" SKIP_RETURN_CODE 77
                       TIMEOUT 600 PROCESSORS 2)
endif()
foreach(fortran no_fortran failing_fortran)
  string(REPLACE "_" "-" flag ${fortran})
  add_test(NAME report.${fortran}
           COMMAND ${Python3_EXECUTABLE} ${check} $<TARGET_FILE:microimpact> ${cases} ${work}/${fortran} --${flag})
  set_tests_properties(report.${fortran} PROPERTIES LABELS "report" SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2)
endforeach()
