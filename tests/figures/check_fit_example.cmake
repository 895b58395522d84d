# The committed fit example (docs/figures/fit/) is what a fresh run writes: its tables within
# the strict tier of microimpact-compare (2 ULP on reals, words and integers exact), the gnuplot
# script the same text, the picture committed.
#   cmake -DCOMPARE=<microimpact-compare> -DCOMMITTED=<docs/figures/fit> -DFRESH=<dir> -P check_fit_example.cmake
set(drifted "")
foreach(name fit.csv fit_points.csv fit_curve.csv)
  execute_process(COMMAND "${COMPARE}" "${COMMITTED}/${name}" "${FRESH}/${name}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(status STREQUAL "0")
    message(STATUS "current: ${name}")
  else()
    message("${name} differs from ${FRESH}/${name} (microimpact-compare exit status ${status}):\n${out}${err}")
    list(APPEND drifted ${name})
  endif()
endforeach()
file(READ "${COMMITTED}/fit.gp" committed_text)
file(READ "${FRESH}/fit.gp" fresh_text)
if(NOT committed_text STREQUAL fresh_text)
  list(APPEND drifted fit.gp)
endif()
foreach(name fit.png fit.json report.txt)
  if(NOT EXISTS "${COMMITTED}/${name}")
    list(APPEND drifted "${name} (not committed)")
  endif()
endforeach()
if(drifted)
  string(REPLACE ";" ", " text "${drifted}")
  message(FATAL_ERROR "the committed fit example is not current: ${text}\n"
                      "Regenerate docs/figures/fit (docs/figures/README.md) if the change is intended.")
endif()
