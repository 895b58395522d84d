# `deck CASE --set ...` runs in the Fortran the case that `sweep CASE --set ...` runs in the C++:
# the deck of the modified case through microimpact_f90, compared ULP by ULP with the sweep.
#   cmake -DMI=... -DF90=... -DCMP=... -DCASE=... -DSETS=K=V,K=V,... -DWORK=dir -P set_deck_xval.cmake
file(MAKE_DIRECTORY ${WORK})
string(REPLACE "," ";" sets "${SETS}")
set(SETS "")
foreach(set IN LISTS sets)
  list(APPEND SETS --set ${set})
endforeach()
foreach(cmd
    "${MI};deck;${CASE};${SETS};--out;${WORK}/set.nml"
    "${F90};sweep;${WORK}/set.nml;${WORK}/set_f90.txt"
    "${MI};sweep;${CASE};${SETS};--out;${WORK}/set_cpp.csv"
    "${CMP};${WORK}/set_f90.txt;${WORK}/set_cpp.csv")
  execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${cmd}: exit status ${rc}\n${out}${err}")
  endif()
endforeach()
message(STATUS "${out}")
