# The legacy Fortran reference on its own: it runs every case of cases/, and bad decks fail
# with a one-line message naming the parameter, exit status 2 and no output file.
set(F90 $<TARGET_FILE:microimpact_f90>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${OUT})

foreach(case_file IN LISTS MICROIMPACT_COR_CASES)
  get_filename_component(name ${case_file} NAME_WE)
  add_test(NAME fortran.sweep.${name}
           COMMAND ${F90} sweep ${MICROIMPACT_DECKS_DIR}/${name}.nml ${OUT}/${name}.txt)
  set_tests_properties(fortran.sweep.${name} PROPERTIES LABELS "fortran")
endforeach()
# check: valid, printed, no simulation (validity.* run it on every case file's deck).
# A case within every validity bound prints only "valid"; one whose fastest impact overlaps
# more than 0.05 R is still valid, after the warning a sweep would give.
add_test(NAME fortran.check.cor_elastic_d000 COMMAND ${F90} check ${MICROIMPACT_DECKS_DIR}/cor_elastic_d000.nml)
set_tests_properties(fortran.check.cor_elastic_d000 PROPERTIES LABELS "fortran" PASS_REGULAR_EXPRESSION "^valid\n$")
add_test(NAME fortran.check.cor_pf500_d035 COMMAND ${F90} check ${MICROIMPACT_DECKS_DIR}/cor_pf500_d035.nml)
set_tests_properties(fortran.check.cor_pf500_d035 PROPERTIES LABELS "fortran"
                     PASS_REGULAR_EXPRESSION "^microimpact_f90: warning: [^\n]*: 12 impacts overlap more than 0\\.05 R [^\n]*h << R\nvalid\n$")
foreach(case_file IN LISTS MICROIMPACT_TRAJ_CASES)
  get_filename_component(name ${case_file} NAME_WE)
  add_test(NAME fortran.run.${name}
           COMMAND ${F90} run ${MICROIMPACT_DECKS_DIR}/${name}.nml - ${OUT}/${name}.txt
                   ${OUT}/${name}.trace.txt)
  set_tests_properties(fortran.run.${name} PROPERTIES LABELS "fortran")
endforeach()

# deck name | the parameter the message must name
set(bad_decks
  "radius_zero|radius: must be a finite number > 0"
  "radius_negative|radius: must be a finite number > 0"
  "radius_nan|radius: must be a finite number > 0 \\(got NaN\\)"
  "mass_zero|mass: must be a finite number > 0"
  "young_negative|young: must be a finite number > 0"
  "substrate_young_nan|substrate_young: must be a finite number > 0"
  "a0_zero|a0: must be a finite number > 0"
  "yield_strength_negative|yield_strength: must be a finite number > 0"
  "yield_strength_zero|yield_strength: must be a finite number > 0"
  "v_min_negative|v_min: must be a finite number > 0"
  "v0_nan|v0: must be a finite number > 0"
  "adhesion_force_negative|adhesion_force: must be a finite number >= 0"
  "adhesion_force_nan|adhesion_force: must be a finite number >= 0"
  "poisson_too_large|poisson: must be in \\(-1, 0.5\\)"
  "poisson_too_small|poisson: must be in \\(-1, 0.5\\)"
  "substrate_poisson_large|substrate_poisson: must be in \\(-1, 0.5\\)"
  "kappa_tomas|yield_strength: kappa_p = p_vdW/p_f = .* must be < 2/3 for adhesion_law \"tomas\". valid with yield_strength > 6\\.74665[0-9]+E\\+007 Pa, or hamaker < 2\\.86008[0-9]+E-020 J, or adhesion_law = \"plastic-core\" \\(which needs kappa_p < 1\\)$"
  "kappa_plastic_core|yield_strength: kappa_p = p_vdW/p_f = .* must be < 1 for adhesion_law \"plastic-core\". valid with yield_strength > 4\\.49776[0-9]+E\\+007 Pa, or hamaker < 2\\.86008[0-9]+E-020 J$"
  "adhesion_law_unknown|adhesion_law: unknown value \"johnson\""
  "unknown_key|cannot read namelist &case: .*radius_um"
  "tail_eps_zero|tail_eps: must be in \\(0, 1. \\(got 0"
  "n_points_one|n_points: must be an integer >= 2"
  "v_range_reversed|v_max: must be greater than v_min"
  "radius_too_large|radius: must be <= 1e-3 m: the contact model is for micro-particles"
  "n_hertz_too_coarse|n_hertz: must be an integer >= 50 \\(got 49\\): fewer steps per Hertz contact time"
  "v_max_absurd|v_max: an impact at .* m/s would overlap by about .* m > R/2")
foreach(entry IN LISTS bad_decks)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  set(deck ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/${name}.nml)
  add_test(NAME fortran.bad_deck.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${F90};sweep;${deck};${OUT}/bad_${name}.txt"
                   -DEXPECT_RC=2 "-DEXPECT_REGEX=^microimpact_f90: error: .*${name}.nml: ${regex}"
                   "-DNO_FILES=${OUT}/bad_${name}.txt"
                   -P ${PROJECT_SOURCE_DIR}/tests/cmake/expect_failure.cmake)
  set_tests_properties(fortran.bad_deck.${name} PROPERTIES LABELS "fortran")
endforeach()

# Bad command lines and unwritable outputs fail the same way.
# fortran_bad_cli(<name> <stderr regex> <arguments of microimpact_f90>...)
function(fortran_bad_cli name regex)
  add_test(NAME fortran.bad_cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${F90};${ARGN}" -DEXPECT_RC=2 "-DEXPECT_REGEX=${regex}"
                   "-DNO_FILES=${OUT}/x.txt" -P ${PROJECT_SOURCE_DIR}/tests/cmake/expect_failure.cmake)
  set_tests_properties(fortran.bad_cli.${name} PROPERTIES LABELS "fortran")
endfunction()
set(good_deck ${MICROIMPACT_DECKS_DIR}/cor_elastic_d000.nml)
fortran_bad_cli(unknown_mode "unknown mode \"sweeep\"" sweeep ${good_deck} ${OUT}/x.txt)
fortran_bad_cli(v0_not_a_number "V0: not a number: \"fast\"" run ${good_deck} fast ${OUT}/x.txt)
fortran_bad_cli(v0_negative "V0: must be a finite number > 0" run ${good_deck} -1 ${OUT}/x.txt)
# V0 is a number of the case-file language, not a list-directed read (1,2 would be 1), as
# --v0 of the C++ (tests/cli, cli.v0_text.*).
foreach(entry IN LISTS MICROIMPACT_V0_NOT_NUMBERS)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 text)
  literal_regex("${text}" regex)
  fortran_bad_cli(v0_text.${name} "^microimpact_f90: error: V0: not a number: \"${regex}\"$"
                  run ${good_deck} "${text}" ${OUT}/x.txt)
endforeach()
fortran_bad_cli(v0_dash_blank "^microimpact_f90: error: V0: not a number: \"- \"$" run ${good_deck} "- " ${OUT}/x.txt)
fortran_bad_cli(v0_absent_from_deck "v0: not set in the deck" run ${good_deck} - ${OUT}/x.txt)
fortran_bad_cli(check_arguments "check: expected DECK" check ${good_deck} ${OUT}/x.txt)
fortran_bad_cli(missing_deck "no_such.nml: cannot open" sweep ${OUT}/no_such.nml ${OUT}/x.txt)
fortran_bad_cli(unwritable_output "no_such_dir/x.txt: cannot write" sweep ${good_deck} ${OUT}/no_such_dir/x.txt)
# A write error after a successful open (/dev/full, a full disk): tests/files (files.fortran_*,
# files.full_disk), side by side with the C++ program.

# gfortran -Wall at -O2 on the core, warnings as errors: sweep.f90 drew "'.key' may be used
# uninitialized" (-Wmaybe-uninitialized, harmless: a deferred-length string assigned in a
# loop), which a build at the project's own flags shows only with optimisation.
if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
  set(fortran_modules ${CMAKE_BINARY_DIR}/legacy_fortran/modules)
  file(MAKE_DIRECTORY ${OUT}/modules_wall)
  foreach(source IN ITEMS core/case_data core/impact_checks core/impact core/sweep core/thresholds)
    string(REPLACE "/" "_" name ${source})
    add_test(NAME fortran.no_warnings.${name}
             COMMAND ${CMAKE_Fortran_COMPILER} -std=f2008 -Wall -fimplicit-none -O2 -Werror -c
                     ${PROJECT_SOURCE_DIR}/legacy_fortran/${source}.f90 -I${fortran_modules}
                     -J${OUT}/modules_wall -o ${OUT}/modules_wall/${name}.o)
    set_tests_properties(fortran.no_warnings.${name} PROPERTIES LABELS "fortran")
  endforeach()
endif()
