# microimpact_find_lammps(<reason var>): finds LAMMPS (LAMMPSConfig.cmake of liblammps-dev,
# which needs MPI) and the headers of the same version in MICROIMPACT_LAMMPS_HEADERS/src.
# Leaves <reason var> empty when everything is there, else says what is missing.
set(MICROIMPACT_LAMMPS_HEADERS /usr/local/src/lammps-headers CACHE PATH
    "Directory whose src/ holds the LAMMPS source headers of the installed version (scripts/get-lammps-headers.sh)")

# "29 Sep 2021" (version.h) as 20210929 (LAMMPS_VERSION of the CMake package).
function(_microimpact_lammps_header_version file out)
  file(STRINGS ${file} line REGEX "#define LAMMPS_VERSION")
  string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _ "${line}")
  set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND months "${CMAKE_MATCH_2}" m)
  math(EXPR m "${m} + 1")
  math(EXPR value "${CMAKE_MATCH_3} * 10000 + ${m} * 100 + ${CMAKE_MATCH_1}")
  set(${out} ${value} PARENT_SCOPE)
endfunction()

function(microimpact_find_lammps reason)
  find_package(MPI QUIET COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    set(${reason} "no MPI for C++ (Debian: mpi-default-dev; scripts/install-deps.sh)" PARENT_SCOPE)
    return()
  endif()
  find_package(LAMMPS QUIET)
  if(NOT LAMMPS_FOUND OR NOT TARGET LAMMPS::lammps)
    set(${reason} "no LAMMPS library (Debian: liblammps-dev; scripts/install-deps.sh)" PARENT_SCOPE)
    return()
  endif()
  set(dir ${MICROIMPACT_LAMMPS_HEADERS}/src)
  if(NOT EXISTS ${dir}/fix_neigh_history.h OR NOT EXISTS ${dir}/fmt/format.h OR NOT EXISTS ${dir}/version.h)
    set(${reason} "no LAMMPS headers in ${dir} (scripts/get-lammps-headers.sh)" PARENT_SCOPE)
    return()
  endif()
  _microimpact_lammps_header_version(${dir}/version.h header_version)
  if(NOT header_version STREQUAL LAMMPS_VERSION)
    set(${reason} "the headers in ${dir} are of LAMMPS ${header_version}, the library is ${LAMMPS_VERSION} "
                  "(scripts/get-lammps-headers.sh fetches the matching ones)" PARENT_SCOPE)
    return()
  endif()
  message(STATUS "pair_style microimpact: LAMMPS ${LAMMPS_VERSION}, headers from ${dir}")
  set(${reason} "" PARENT_SCOPE)
endfunction()
