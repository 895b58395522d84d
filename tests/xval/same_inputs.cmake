# The `# input:` lines of a Fortran table and of a C++ table of the same case name the same
# keys in the same order with the same values: numbers compared as texts once the exponent
# is written alike (the Fortran's 1.0E-002 and the C++'s 1.0e-02 are the same 18 digits).
#   cmake -DFORTRAN=<file> -DCPP=<file> -P same_inputs.cmake
foreach(side FORTRAN CPP)
  file(STRINGS "${${side}}" lines REGEX "^# input: ")
  set(normalised "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "[eE]([-+])0*([0-9])" "e\\1\\2" line "${line}")
    list(APPEND normalised "${line}")
  endforeach()
  set(${side}_inputs "${normalised}")
endforeach()
list(LENGTH FORTRAN_inputs n)
if(n EQUAL 0)
  message(FATAL_ERROR "no # input: lines in ${FORTRAN}")
endif()
if(NOT FORTRAN_inputs STREQUAL CPP_inputs)
  string(REPLACE ";" "\n  " f "${FORTRAN_inputs}")
  string(REPLACE ";" "\n  " c "${CPP_inputs}")
  message(FATAL_ERROR "the input lines differ:\nFortran:\n  ${f}\nC++:\n  ${c}")
endif()
message(STATUS "${n} input lines, the same in both")
