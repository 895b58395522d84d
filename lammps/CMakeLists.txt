# pair_style microimpact for LAMMPS (docs/lammps.md): a plugin with the standard
# lammpsplugin_init entry point, built against the installed LAMMPS library (Debian 12:
# liblammps-dev, LAMMPSConfig.cmake) plus the full header set of the same version
# (scripts/get-lammps-headers.sh), and its tests (label lammps).
#
# The contact law is the kernels' (microimpact::kernels, MIT, C++ standard library only);
# nothing here links the core or GSL (GPL-3.0), which a GPL-2.0 LAMMPS must not load.
#
# Built where MICROIMPACT_WITH_LAMMPS is ON, or AUTO (the default) and LAMMPS, MPI and the
# headers are found; otherwise the lammps tests report SKIP.

set(_lammps_reason "")
if(MICROIMPACT_WITH_LAMMPS STREQUAL "OFF")
  set(_lammps_reason "MICROIMPACT_WITH_LAMMPS=OFF")
else()
  include(${CMAKE_CURRENT_SOURCE_DIR}/find_lammps.cmake)
  microimpact_find_lammps(_lammps_reason)
endif()

if(_lammps_reason)
  if(MICROIMPACT_WITH_LAMMPS STREQUAL "ON")
    message(FATAL_ERROR "MICROIMPACT_WITH_LAMMPS=ON but ${_lammps_reason}")
  endif()
  message(STATUS "pair_style microimpact for LAMMPS not built: ${_lammps_reason} (ctest -L lammps reports SKIP)")
  add_test(NAME lammps.unavailable COMMAND ${CMAKE_COMMAND} -E echo "SKIP: not built: ${_lammps_reason}")
  set_tests_properties(lammps.unavailable PROPERTIES LABELS "lammps" SKIP_REGULAR_EXPRESSION "SKIP")
  return()
endif()

set(MICROIMPACT_LAMMPS_OUT ${CMAKE_BINARY_DIR}/lammps)

# The LAMMPS headers: the source tree's src/ BEFORE everything else, so that its bundled fmt 7
# (namespace fmt::v7_lmp, whose symbols liblammps exports) wins over a system fmt.
add_library(microimpact_lammps_headers INTERFACE)
target_include_directories(microimpact_lammps_headers SYSTEM BEFORE INTERFACE ${MICROIMPACT_LAMMPS_HEADERS}/src)
target_link_libraries(microimpact_lammps_headers INTERFACE LAMMPS::lammps)
target_compile_definitions(microimpact_lammps_headers INTERFACE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

# The pair style and fix wall/microimpact. Kernels only: no core, no io (tests/structure checks it).
add_library(microimpact_lammps_style OBJECT
  src/contact_coeffs.cpp
  src/fix_wall_microimpact.cpp
  src/friction_coeffs.cpp
  src/pair_microimpact.cpp
  src/pair_microimpact_compute.cpp
  src/pair_microimpact_friction.cpp
  src/pair_microimpact_restart.cpp)
# Hidden symbols, and the kernels' too (--exclude-libs): calls inside the plugin are direct,
# not through the PLT, and the plugin exports only lammpsplugin_init.
set_target_properties(microimpact_lammps_style PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(microimpact_lammps_style PUBLIC microimpact_lammps_headers microimpact::kernels
                                               PRIVATE microimpact_numerics microimpact_warnings)

# microimpactplugin.so: `plugin load` (LAMMPS with PLUGIN) or lmp_plugin_loader (without).
# Linked against liblammps.so.0, the library Debian's lmp, the python module and
# lmp_microimpact all use, so every symbol is checked at link time.
add_library(microimpactplugin MODULE src/plugin.cpp)
target_link_libraries(microimpactplugin PRIVATE microimpact_lammps_style microimpact_numerics)
target_link_options(microimpactplugin PRIVATE "LINKER:--no-undefined" "LINKER:--exclude-libs,ALL")
set_target_properties(microimpactplugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${MICROIMPACT_LAMMPS_OUT}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The loader of plugins for a LAMMPS without PLUGIN (used through ctypes from Debian's lmp's
# `python` command, and by lmp_microimpact).
add_library(lmp_plugin_loader SHARED src/lmp_plugin_loader.cpp)
target_link_libraries(lmp_plugin_loader PUBLIC microimpact_lammps_headers PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(lmp_plugin_loader PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MICROIMPACT_LAMMPS_OUT})

add_executable(lmp_microimpact src/lmp_plugin_driver.cpp)
target_link_libraries(lmp_microimpact PRIVATE lmp_plugin_loader)
set_target_properties(lmp_microimpact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${MICROIMPACT_LAMMPS_OUT})
add_dependencies(lmp_microimpact microimpactplugin)

add_subdirectory(tests)
