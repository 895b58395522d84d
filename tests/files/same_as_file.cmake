# A command run in WORKDIR must succeed and write exactly the bytes of EXPECTED: to OUT if
# given (removed first), else to standard output. ROWS_ONLY: the # lines of the output (its
# provenance header) are left out of the comparison.
#   cmake -DCMD="prog;arg;..." -DWORKDIR=dir -DEXPECTED=file [-DOUT=file] [-DROWS_ONLY=1] -P same_as_file.cmake
if(DEFINED OUT)
  file(REMOVE "${OUT}")
endif()
execute_process(COMMAND ${CMD} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "exit status ${rc}: ${err}")
endif()
if(DEFINED OUT)
  file(READ "${OUT}" out)
endif()
if(ROWS_ONLY)
  string(REGEX REPLACE "(^|\n)#[^\n]*" "\\1" out "${out}")
  string(REGEX REPLACE "^\n+" "" out "${out}")
endif()
file(READ "${EXPECTED}" expected)
if(NOT out STREQUAL expected)
  message(FATAL_ERROR "the output differs from ${EXPECTED}")
endif()
message(STATUS "same bytes as ${EXPECTED}")
