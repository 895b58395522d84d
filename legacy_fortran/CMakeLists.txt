# The legacy Fortran reference: microimpact_f90.
add_executable(microimpact_f90
  src/mi_kinds.f90
  src/case_input.f90
  src/material.f90
  src/contact_law.f90
  src/impact.f90
  src/sweep.f90
  src/report_io.f90
  src/microimpact_f90.f90)
set_target_properties(microimpact_f90 PROPERTIES
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Namelist decks generated from cases/*.toml, one per case, at build time.
set(MICROIMPACT_DECKS_DIR ${CMAKE_BINARY_DIR}/decks CACHE INTERNAL "")
set(_decks "")
foreach(case_file IN LISTS MICROIMPACT_COR_CASES MICROIMPACT_TRAJ_CASES)
  get_filename_component(name ${case_file} NAME_WE)
  set(deck ${MICROIMPACT_DECKS_DIR}/${name}.nml)
  add_custom_command(OUTPUT ${deck}
    COMMAND ${CMAKE_COMMAND} -DIN=${case_file} -DOUT=${deck}
            -P ${PROJECT_SOURCE_DIR}/cmake/toml_to_namelist.cmake
    DEPENDS ${case_file} ${PROJECT_SOURCE_DIR}/cmake/toml_to_namelist.cmake
    COMMENT "Namelist deck ${name}.nml" VERBATIM)
  list(APPEND _decks ${deck})
endforeach()
add_custom_target(fortran_decks ALL DEPENDS ${_decks})
