# Runs a command and checks its exit status and, optionally, its output:
#   cmake -DEXPECT=<status> [-DREGEX=<regex>] -P expect_exit.cmake -- <command> [args...]
# Passes when the exit status is exactly EXPECT (a crash never is: CTest would see a signal
# name, not a number) and, if REGEX is given, the combined stdout and stderr match it.
# The output is always echoed, so `ctest --output-on-failure` shows what the command said.
if(NOT DEFINED EXPECT)
  message(FATAL_ERROR "usage: cmake -DEXPECT=<status> [-DREGEX=<regex>] -P expect_exit.cmake -- <command> [args...]")
endif()

set(command)
set(after_separator FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last})
  if(after_separator)
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif("${CMAKE_ARGV${i}}" STREQUAL "--")
    set(after_separator TRUE)
  endif()
endforeach()
if(NOT command)
  message(FATAL_ERROR "expect_exit.cmake: no command after --")
endif()

execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${status}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT}")
endif()
if(DEFINED REGEX AND NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match the regex: ${REGEX}")
endif()
