# `microimpact fit` reads the program's own `sweep --out` table as data, also where the
# table has COR values slightly above 1 (within the energy check's tolerance: CASE has them).
#   cmake -DMI=microimpact -DCASE=cor_above_one.toml -DDIR=out/fit_sweep -P fit_reads_sweep.cmake
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
execute_process(COMMAND ${MI} sweep ${CASE} --out ${DIR}/sweep.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "sweep: exit status ${rc}\n${err}")
endif()
file(READ "${DIR}/sweep.csv" table)
if(NOT table MATCHES "\n[0-9.e+-]+,1\\.0000[0-9]+e\\+00,rebound")
  message(FATAL_ERROR "the sweep has no COR above 1 to read back:\n${table}")
endif()
execute_process(COMMAND ${MI} fit ${CASE} --data ${DIR}/sweep.csv --free damping --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "fit: exit status ${rc}\n${err}")
endif()
string(JSON n GET "${out}" n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "fit read ${n} points of the sweep's 6")
endif()
message(STATUS "ok")
