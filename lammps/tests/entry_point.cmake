# microimpactplugin.so exports lammpsplugin_init (C linkage), what `plugin load` of a LAMMPS
# with the PLUGIN package looks for.   cmake -DPLUGIN=<file> -P entry_point.cmake
find_program(NM nm REQUIRED)
execute_process(COMMAND ${NM} -D --defined-only ${PLUGIN} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT symbols MATCHES "[0-9a-f]+ T lammpsplugin_init\n")
  message(FATAL_ERROR "${PLUGIN} does not export lammpsplugin_init:\n${symbols}")
endif()
if(symbols MATCHES " T gsl_")
  message(FATAL_ERROR "${PLUGIN} contains GSL code")
endif()
message(STATUS "${PLUGIN} exports lammpsplugin_init")
