# Two command lines must both succeed and print byte-identical standard output
# (e.g. a sweep with one worker thread and with several).
#   cmake -DCMD_A="prog;arg;..." -DCMD_B="prog;arg;..." -P same_output.cmake
foreach(which A B)
  execute_process(COMMAND ${CMD_${which}} RESULT_VARIABLE rc OUTPUT_VARIABLE out_${which} ERROR_VARIABLE err)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${CMD_${which}}: exit status ${rc}\n${err}")
  endif()
endforeach()
if(out_A STREQUAL "")
  message(FATAL_ERROR "no output from ${CMD_A}")
endif()
if(NOT out_A STREQUAL out_B)
  message(FATAL_ERROR "outputs differ:\n--- ${CMD_A}\n${out_A}\n--- ${CMD_B}\n${out_B}")
endif()
message(STATUS "identical outputs")
