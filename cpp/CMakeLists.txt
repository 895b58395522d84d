# libmicroimpact: one physics concept per file; the microimpact command line on top.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)

add_library(microimpact_lib
  src/case_file.cpp
  src/fortran_text.cpp
  src/material.cpp
  src/contact_law.cpp
  src/impact.cpp
  src/reference_integrator.cpp
  src/adaptive_integrator.cpp
  src/parallel.cpp
  src/sweep.cpp
  src/thresholds.cpp
  src/output.cpp
  src/reproduce.cpp
  src/paper.cpp
  src/figures.cpp)
target_include_directories(microimpact_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(microimpact_lib PUBLIC PkgConfig::GSL Threads::Threads fmt::fmt)
if(MICROIMPACT_FUZZ)
  # The fuzzer needs toml++ compiled into the instrumented reader (header-only mode) to see
  # its coverage; Debian's shared library is not instrumented. NDEBUG as in Debian's build:
  # toml++ 3.3 has debug assertions that fire on inputs its parser then rejects properly
  # (e.g. `[=0`, found by the fuzzer; tests/cli checks the release behaviour).
  target_compile_definitions(microimpact_lib PRIVATE TOML_HEADER_ONLY=1 NDEBUG)
  target_include_directories(microimpact_lib PRIVATE ${TOMLPLUSPLUS_INCLUDE_DIRS})
else()
  target_link_libraries(microimpact_lib PRIVATE PkgConfig::TOMLPLUSPLUS)
endif()
set_target_properties(microimpact_lib PROPERTIES OUTPUT_NAME microimpact)
# Where `microimpact reproduce` finds the paper's cases when not told otherwise.
target_compile_definitions(microimpact_lib PRIVATE
  MICROIMPACT_DEFAULT_CASES_DIR="${MICROIMPACT_CASES_DIR}")

add_executable(microimpact app/main.cpp)
target_link_libraries(microimpact PRIVATE microimpact_lib CLI11::CLI11)
set_target_properties(microimpact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(microimpact PRIVATE
  MICROIMPACT_DEFAULT_CASES_DIR="${MICROIMPACT_CASES_DIR}"
  MICROIMPACT_VERSION="${PROJECT_VERSION}")
add_subdirectory(tools)
