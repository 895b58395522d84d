# Cross-validation of the C++ port against the legacy Fortran reference, strict tier
# (compare/README.md): identical outcomes, integers and nulls, <= 2 ULP on every real. A build
# whose flags change the rounding (FMA, x87; cmake/fp_check.cmake sets MICROIMPACT_XVAL_TIER)
# is held at the physical tier instead (docs/validation.md).
# One comparison per COR curve, per curve's thresholds and per trajectory of the paper (cases/).
# Both programs run from the same case file (the Fortran from its generated deck); CTest
# fixtures order the runs before the comparisons. Without gfortran the Fortran side is the
# committed output in tests/reference/ (made by tests/reference/regenerate.sh).
set(CPP $<TARGET_FILE:microimpact>)
set(CMP $<TARGET_FILE:microimpact-compare>)
if(MICROIMPACT_XVAL_TIER STREQUAL "physical")
  list(APPEND CMP --physical)
endif()
if(MICROIMPACT_WITH_FORTRAN)
  set(F90 $<TARGET_FILE:microimpact_f90>)
endif()
set(XV ${CMAKE_CURRENT_BINARY_DIR})
set(REF ${PROJECT_SOURCE_DIR}/tests/reference)
file(MAKE_DIRECTORY ${XV}/fortran ${XV}/cpp)

# Registers the Fortran side of one output: a run of microimpact_f90 into ${XV}/fortran,
# or nothing (the committed reference is used). Sets <var> to the file to compare. The paper's
# cases have committed references (REFERENCED), the two-sphere cases of cases/spheres/ do not.
function(xval_fortran_side var name fixture)
  if(MICROIMPACT_WITH_FORTRAN)
    set(${var} ${XV}/fortran/${name} PARENT_SCOPE)
    add_test(NAME xval.run_fortran.${fixture} COMMAND ${ARGN})
    set_tests_properties(xval.run_fortran.${fixture} PROPERTIES
      FIXTURES_SETUP f.${fixture} LABELS "xval")
    if(NOT REFERENCED)
      return()
    endif()
    # The committed reference must still be what the Fortran produces (comments aside).
    add_test(NAME xval.reference_current.${fixture}
             COMMAND ${CMP} ${REF}/${name} ${XV}/fortran/${name})
    set_tests_properties(xval.reference_current.${fixture} PROPERTIES
      FIXTURES_REQUIRED f.${fixture} LABELS "xval")
  else()
    set(${var} ${REF}/${name} PARENT_SCOPE)
  endif()
endfunction()

function(xval_compare fixture fortran_file cpp_file)
  add_test(NAME xval.${fixture} COMMAND ${CMP} ${ARGN} ${fortran_file} ${cpp_file})
  set(required c.${fixture})
  if(MICROIMPACT_WITH_FORTRAN)
    list(APPEND required f.${fixture})
  endif()
  set_tests_properties(xval.${fixture} PROPERTIES FIXTURES_REQUIRED "${required}" LABELS "xval")
endfunction()

function(xval_cpp_side fixture)
  add_test(NAME xval.run_cpp.${fixture} COMMAND ${ARGN})
  set_tests_properties(xval.run_cpp.${fixture} PROPERTIES FIXTURES_SETUP c.${fixture} LABELS "xval")
endfunction()

function(xval_curves)
foreach(case_file IN LISTS ARGN)
  get_filename_component(name ${case_file} NAME_WE)
  set(deck ${MICROIMPACT_DECKS_DIR}/${name}.nml)

  xval_fortran_side(f_sweep ${name}.txt curve.${name}
                    ${F90} sweep ${deck} ${XV}/fortran/${name}.txt)
  xval_cpp_side(curve.${name} ${CPP} sweep ${case_file} --jobs 1 --out ${XV}/cpp/${name}.csv)
  # At the physical tier, grid points within 1e-6 of a committed threshold may flip.
  set(near "")
  if(MICROIMPACT_XVAL_TIER STREQUAL "physical" AND EXISTS ${REF}/${name}.thresholds.txt)
    set(near --thresholds ${REF}/${name}.thresholds.txt)
  endif()
  xval_compare(curve.${name} ${f_sweep} ${XV}/cpp/${name}.csv ${near})

  xval_fortran_side(f_th ${name}.thresholds.txt thresholds.${name}
                    ${F90} thresholds ${deck} ${XV}/fortran/${name}.thresholds.txt)
  xval_cpp_side(thresholds.${name} ${CPP} thresholds ${case_file} --jobs 1
                --out ${XV}/cpp/${name}.thresholds.csv)
  xval_compare(thresholds.${name} ${f_th} ${XV}/cpp/${name}.thresholds.csv)
endforeach()
endfunction()

function(xval_trajectories)
foreach(case_file IN LISTS ARGN)
  get_filename_component(name ${case_file} NAME_WE)
  set(deck ${MICROIMPACT_DECKS_DIR}/${name}.nml)
  # One run of each program gives the report and the trace; both are compared.
  xval_fortran_side(f_rep ${name}.txt trajectory.${name}
                    ${F90} run ${deck} - ${XV}/fortran/${name}.txt ${XV}/fortran/${name}.trace.txt)
  if(MICROIMPACT_WITH_FORTRAN AND REFERENCED)
    add_test(NAME xval.reference_current.trace.${name}
             COMMAND ${CMP} ${REF}/${name}.trace.txt ${XV}/fortran/${name}.trace.txt)
    set_tests_properties(xval.reference_current.trace.${name} PROPERTIES
      FIXTURES_REQUIRED f.trajectory.${name} LABELS "xval")
  endif()
  if(MICROIMPACT_WITH_FORTRAN)
    set(f_trace ${XV}/fortran/${name}.trace.txt)
  else()
    set(f_trace ${REF}/${name}.trace.txt)
  endif()
  xval_cpp_side(trajectory.${name} ${CPP} run ${case_file} --out ${XV}/cpp/${name}.csv
                --trace ${XV}/cpp/${name}.trace.csv)
  xval_compare(trajectory.${name} ${f_rep} ${XV}/cpp/${name}.csv)
  add_test(NAME xval.trajectory.${name}.trace COMMAND ${CMP} ${f_trace} ${XV}/cpp/${name}.trace.csv)
  set(required c.trajectory.${name})
  if(MICROIMPACT_WITH_FORTRAN)
    list(APPEND required f.trajectory.${name})
  endif()
  set_tests_properties(xval.trajectory.${name}.trace PROPERTIES
    FIXTURES_REQUIRED "${required}" LABELS "xval")
endforeach()
endfunction()

set(REFERENCED ON)
xval_curves(${MICROIMPACT_COR_CASES})
xval_trajectories(${MICROIMPACT_TRAJ_CASES})
# The two-sphere cases (docs/model.md section 7), the linear and list grids of cases/grids/
# (section 6.1) and the literature's keys of cases/literature/ (section 1.5) are compared with a
# Fortran run only; for the grids and the literature's keys the header's input lines (the
# grid's keys, the keys given and those set by literature keys, as null) are compared too.
set(REFERENCED OFF)
if(MICROIMPACT_WITH_FORTRAN)
  xval_curves(${MICROIMPACT_SPHERE_COR_CASES} ${MICROIMPACT_GRID_COR_CASES} ${MICROIMPACT_LITERATURE_COR_CASES})
  xval_trajectories(${MICROIMPACT_SPHERE_TRAJ_CASES})
  foreach(case_file IN LISTS MICROIMPACT_GRID_COR_CASES MICROIMPACT_LITERATURE_COR_CASES)
    get_filename_component(name ${case_file} NAME_WE)
    add_test(NAME xval.inputs.${name}
             COMMAND ${CMAKE_COMMAND} -DFORTRAN=${XV}/fortran/${name}.txt -DCPP=${XV}/cpp/${name}.csv
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/same_inputs.cmake)
    set_tests_properties(xval.inputs.${name} PROPERTIES
      FIXTURES_REQUIRED "c.curve.${name};f.curve.${name}" LABELS "xval")
  endforeach()
else()
  add_test(NAME xval.spheres COMMAND ${CMAKE_COMMAND} -E echo "SKIP: no Fortran compiler, no reference for cases/spheres and cases/grids")
  set_tests_properties(xval.spheres PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP" LABELS "xval")
endif()
