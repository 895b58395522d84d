# Run a command that must fail cleanly: exit status EXPECT_RC, stderr matching EXPECT_REGEX
# (one line), and no file or directory left at each path of NO_FILES (a ;-list, removed
# before the run).
# ALLOW_WARNINGS: "prog: warning: ..." lines about the case may come before that line.
# ALLOW_PROGRESS: progress lines "[N/M] ..." (reproduce's finished cases) may come before it.
# NO_GLOB: a pattern (a temporary file's, say) that nothing may match after the run.
# INPUT: a file fed to the command's standard input.
#   cmake -DCMD="prog;arg;..." -DEXPECT_RC=2 -DEXPECT_REGEX=... -DNO_FILES=... [-DALLOW_WARNINGS=1]
#         [-DNO_GLOB=pattern] [-DINPUT=file] -P expect_failure.cmake
foreach(f IN LISTS NO_FILES)
  file(REMOVE_RECURSE "${f}")  # a directory of outputs too
endforeach()
set(input_args "")
if(INPUT)
  set(input_args INPUT_FILE "${INPUT}")
endif()
execute_process(COMMAND ${CMD} ${input_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(err_lines "${err}")
if(ALLOW_WARNINGS)
  string(REGEX REPLACE "[^\n]*: warning: [^\n]*\n" "" err_lines "${err}")
endif()
if(ALLOW_PROGRESS)
  string(REGEX REPLACE "\\[[0-9]+/[0-9]+\\] [^\n]*\n" "" err_lines "${err_lines}")
endif()
string(STRIP "${err_lines}" err_stripped)
if(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECT_RC}\nstderr: ${err}\nstdout: ${out}")
endif()
if(NOT err_stripped MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_REGEX}':\n${err}")
endif()
if(err_stripped MATCHES "\n")
  message(FATAL_ERROR "expected a one-line message, got:\n${err}")
endif()
foreach(f IN LISTS NO_FILES)
  if(EXISTS "${f}")
    message(FATAL_ERROR "output file left behind: ${f}")
  endif()
endforeach()
if(DEFINED NO_GLOB)
  file(GLOB left LIST_DIRECTORIES true "${NO_GLOB}")
  if(left)
    message(FATAL_ERROR "left behind: ${left}")
  endif()
endif()
message(STATUS "failed as expected (${rc}): ${err_stripped}")
