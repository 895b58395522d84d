# The committed scatter example (docs/figures/scatter/) is what a fresh run writes: its tables
# within the strict tier of microimpact-compare (2 ULP on reals, words and integers exact), the
# gnuplot script the same text, the picture committed.
#   cmake -DCOMPARE=<microimpact-compare> -DCOMMITTED=<docs/figures/scatter> -DFRESH=<dir> -P check_scatter_example.cmake
set(drifted "")
foreach(name bands.csv thresholds.csv samples.csv)
  execute_process(COMMAND "${COMPARE}" "${COMMITTED}/${name}" "${FRESH}/${name}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(status STREQUAL "0")
    message(STATUS "current: ${name}")
  else()
    message("${name} differs from ${FRESH}/${name} (microimpact-compare exit status ${status}):\n${out}${err}")
    list(APPEND drifted ${name})
  endif()
endforeach()
file(READ "${COMMITTED}/scatter.gp" committed_text)
file(READ "${FRESH}/scatter.gp" fresh_text)
if(NOT committed_text STREQUAL fresh_text)
  list(APPEND drifted scatter.gp)
endif()
if(NOT EXISTS "${COMMITTED}/scatter.png")
  list(APPEND drifted "scatter.png (not committed)")
endif()
if(drifted)
  string(REPLACE ";" ", " text "${drifted}")
  message(FATAL_ERROR "the committed scatter example is not current: ${text}\n"
                      "Regenerate docs/figures/scatter (docs/figures/README.md) if the change is intended.")
endif()
