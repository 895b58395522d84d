cmake_minimum_required(VERSION 3.25)
project(microimpact VERSION 0.2.0
        DESCRIPTION "Normal impact of adhesive elastic-plastic micro-particles"
        LANGUAGES C CXX)

# The legacy Fortran reference is built where a Fortran compiler exists; elsewhere the
# cross-validation compares against the committed reference outputs in tests/reference/.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  set(_fortran_default ON)
else()
  set(_fortran_default OFF)
endif()
option(MICROIMPACT_WITH_FORTRAN "Build the legacy Fortran reference" ${_fortran_default})
option(MICROIMPACT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MICROIMPACT_FUZZ "Build the libFuzzer target of the case reader (clang only, see fuzz/)" OFF)
set(MICROIMPACT_WITH_LAMMPS AUTO CACHE STRING
    "Build pair_style microimpact for LAMMPS (lammps/): AUTO = where LAMMPS and its headers are found, ON, OFF")
set_property(CACHE MICROIMPACT_WITH_LAMMPS PROPERTY STRINGS AUTO ON OFF)
if(MICROIMPACT_WITH_FORTRAN)
  enable_language(Fortran)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(cmake/numerics.cmake)

if(MICROIMPACT_SANITIZE)
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined;-fno-omit-frame-pointer;-fno-sanitize-recover=all>")
  add_link_options("$<$<LINK_LANGUAGE:CXX>:-fsanitize=address,undefined>")
endif()
if(MICROIMPACT_FUZZ)
  # Coverage instrumentation for the library too, so the fuzzer sees the reader's branches.
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link>")
endif()

# Third-party libraries, found once for every layer.
find_package(PkgConfig REQUIRED)
find_package(GSL REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
include(cmake/python.cmake)

enable_testing()

# Case files: the one source of truth for every curve and trajectory (cases/*.toml).
# The Fortran reads a namelist deck generated mechanically from each.
set(MICROIMPACT_CASES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cases)
file(GLOB MICROIMPACT_COR_CASES CONFIGURE_DEPENDS ${MICROIMPACT_CASES_DIR}/cor_*.toml)
file(GLOB MICROIMPACT_TRAJ_CASES CONFIGURE_DEPENDS ${MICROIMPACT_CASES_DIR}/traj_*.toml)
list(SORT MICROIMPACT_COR_CASES)
list(SORT MICROIMPACT_TRAJ_CASES)
# Two spheres (not paper curves): cross-validated like the paper's cases, not reproduced.
file(GLOB MICROIMPACT_SPHERE_COR_CASES CONFIGURE_DEPENDS ${MICROIMPACT_CASES_DIR}/spheres/cor_*.toml)
file(GLOB MICROIMPACT_SPHERE_TRAJ_CASES CONFIGURE_DEPENDS ${MICROIMPACT_CASES_DIR}/spheres/traj_*.toml)
list(SORT MICROIMPACT_SPHERE_COR_CASES)
list(SORT MICROIMPACT_SPHERE_TRAJ_CASES)
# Linear and list velocity grids (not paper curves): cross-validated, not reproduced.
file(GLOB MICROIMPACT_GRID_COR_CASES CONFIGURE_DEPENDS ${MICROIMPACT_CASES_DIR}/grids/cor_*.toml)
list(SORT MICROIMPACT_GRID_COR_CASES)
# Cases in the literature's keys (docs/model.md section 1.5): cross-validated, not reproduced.
file(GLOB MICROIMPACT_LITERATURE_COR_CASES CONFIGURE_DEPENDS ${MICROIMPACT_CASES_DIR}/literature/cor_*.toml)
list(SORT MICROIMPACT_LITERATURE_COR_CASES)

if(MICROIMPACT_WITH_FORTRAN)
  add_subdirectory(legacy_fortran)
endif()
add_subdirectory(cpp)
add_subdirectory(compare)
add_subdirectory(tests)
add_subdirectory(lammps)  # builds only where LAMMPS is found; otherwise its tests report SKIP
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
if(MICROIMPACT_FUZZ)
  add_subdirectory(fuzz)
endif()

include(cmake/install.cmake)
