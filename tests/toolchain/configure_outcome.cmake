# Configures the project SRC afresh in WORK with the cache entries ARGS (a ;-list of -D...)
# and checks the outcome: EXPECT "refused" (configure fails) or "configured"; its output, with
# CMake's line wrapping undone, must match REGEX. WRAP_CXX: a compiler wrapper WORK/wrapped-c++
# that runs `WRAP_CXX "$@" WRAP_FLAGS` is made and used as the C++ compiler, like a toolchain
# file or a distribution's compiler adding flags after the project's.
#   cmake -DSRC=... -DWORK=... -DARGS=... -DEXPECT=refused -DREGEX=... [-DWRAP_CXX=g++ -DWRAP_FLAGS=...] -P configure_outcome.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
if(WRAP_CXX)
  file(WRITE "${WORK}/wrapped-c++" "#!/bin/sh\nexec ${WRAP_CXX} \"$@\" ${WRAP_FLAGS}\n")
  file(CHMOD "${WORK}/wrapped-c++" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  list(APPEND ARGS "-DCMAKE_CXX_COMPILER=${WORK}/wrapped-c++")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SRC}" -B "${WORK}/build" -DCMAKE_BUILD_TYPE= ${ARGS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX REPLACE "[ \t\r\n]+" " " text "${out} ${err}")
if(EXPECT STREQUAL "refused" AND rc EQUAL 0)
  message(FATAL_ERROR "configured, but a refusal was expected:\n${out}\n${err}")
elseif(EXPECT STREQUAL "configured" AND NOT rc EQUAL 0)
  message(FATAL_ERROR "refused, but it should configure:\n${err}")
endif()
if(NOT text MATCHES "${REGEX}")
  message(FATAL_ERROR "the output does not match '${REGEX}':\n${out}\n${err}")
endif()
string(REGEX MATCH "microimpact: [^.]*\\." said "${text}")
message(STATUS "${EXPECT} as expected: ${said}")
file(REMOVE_RECURSE "${WORK}")
